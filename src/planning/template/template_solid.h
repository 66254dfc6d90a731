// A template's top (a cut piece of the bone surface, outward as the bone is)
// closed into a solid that stands on a printer's bed: its inner holes filled,
// walls straight down from its outline to a flat base square to a direction
// (base_direction.h), the base below its lowest point by a depth; a pilot hole's rim cut
// in the top is given the hole's wall along its axis, through to the base or
// blind (pilot_hole_wall.h).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/expected.h"
#include "mesh/tri_mesh.h"
#include "planning/template/pilot_hole_wall.h"
#include "planning/template/wall_label.h"

namespace platefit {

struct TemplateSolid {
    TriMesh mesh;                   // the top's triangles first, then the fills, walls and base
    std::size_t topTriangles = 0;   // how many of the first triangles are the top
    std::size_t wallsFirst = 0;     // the fills of its inner holes before it, the walls and base from it
    glm::vec3 up{0.0f, 0.0f, 1.0f}; // the base's normal, out of the top (base_direction.h)
    float baseLevel = 0.0f;         // dot(p, up) of every point of the base
    std::size_t holesFilled = 0;    // inner outlines of the top, each closed by triangles over it
    std::vector<PilotHoleWall> pilotHoles;
    std::optional<WallLabel> label; // engraved in its side wall, when a stretch of it has room
};

// Fails, saying why, when the top has no triangle or no outline, when its
// outline touches itself at a corner, or when the outline seen along up folds
// over itself (the base could not be flat and simple). The outline with the
// largest area seen along up is the outer one; every other is a hole in the
// top (a hole in the bone, say), filled with triangles between its corners
// that, seen along up, split it as ear clipping does (so a top that is a
// height field stays one), except the rims of the pilot holes cut in it (cutPilotHoles): each is
// given a wall along its axis (addPilotHoleWall), and the base has a hole
// where one runs through. Fails, naming the hole, when a hole's rim is not
// an outline of its own in the top, or a blind one has no room. A label, when not empty, is engraved
// into the wall (engraveLabel, laid out as asked) where it has room.
// Fills every hole of the top (every outline but the one of largest area seen
// along up) as closeIntoSolid does, with triangles of the top: a pilot hole
// cut after that passes through the fill where the bone has a hole under its
// ring. Returns how many were filled (none when the outline touches itself:
// closeIntoSolid then says so).
std::size_t fillBoneHoles(TriMesh& top, const glm::vec3& up);

Expected<TemplateSolid> closeIntoSolid(const TriMesh& top, const glm::vec3& up, float baseDepthMm,
                                       std::span<const PilotHole> holes = {}, const std::string& label = {},
                                       LabelLayout layout = LabelLayout::AsItStands);

} // namespace platefit
