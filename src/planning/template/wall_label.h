// A template's label (its plates' numbers) engraved into its side wall:
// the straightest stretch of wall that is long and tall enough is
// triangulated with a hole for each seven-segment stroke, and each hole is a
// pocket kLabelDepthMm deep into the solid, so the label is part of the one
// shell. It reads from outside, upright, left to right.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace platefit {

inline constexpr float kLabelDepthMm = 0.5f;
// The label keeps this far from the stretch's ends and its foot; from the top
// of the wall, where the bone may fall inward, farther.
inline constexpr float kLabelClearanceMm = 0.5f;
inline constexpr float kLabelTopClearanceMm = 1.0f;
// The stretch's corners stand at most this far off the straight line between
// its ends (seen along up): the wall there is near enough to flat for its
// triangles, flat across the stretch, to keep within it and for the pockets,
// all cut square to that line, to be kLabelDepthMm deep within a few
// hundredths. (The wall around a straight plate is the margin's offset of its
// rings' discs: arcs of 8.5 mm at the default margin, 0.3 mm off a chord of
// 4.6 mm, the length "12" takes.)
inline constexpr float kLabelStraightnessMm = 0.4f;

struct WallLabel {
    std::string text;
    glm::vec3 outward{0.0f}; // the stretch's outward normal, across the wall
    std::size_t pockets = 0; // one per stroke
    std::size_t first = 0;   // its triangles in the solid: [first, end)
    std::size_t end = 0;
};

// Engraves text into the wall that addWall built from the top's outer outline
// `loop` down to `below` (its triangles from wallFirst, two per edge of the
// loop, in the loop's order): that wall's triangles along the stretch chosen
// are replaced by the labelled stretch, appended at the end. Empty, the mesh
// untouched, when no stretch is long, tall and straight enough.
//
// The stretch's wall, with the strokes' holes, is split into triangles as it
// stands, or laid flat (along it, up from the base): then its corners on the
// base lie on one line and no triangle has three of them (as it stands, one
// may lie in the base's plane, where the base's triangles may meet it).
enum class LabelLayout { AsItStands, LaidFlat };
std::optional<WallLabel> engraveLabel(TriMesh& mesh, const std::vector<std::uint32_t>& loop,
                                      const std::vector<std::uint32_t>& below, std::size_t wallFirst,
                                      const glm::vec3& up, float baseLevel, const std::string& text,
                                      LabelLayout layout = LabelLayout::AsItStands);

} // namespace platefit
