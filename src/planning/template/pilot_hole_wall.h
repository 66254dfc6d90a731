// A pilot hole's wall in a template's solid: from its rim (a loop cut in the
// top, cutPilotHoles) down its axis, through to the base when the axis
// reaches the base inside the base's outline and is not too steep for it,
// else blind: as deep along the axis as the solid has room for, up to
// kBlindPilotHoleDeepestMm, ending in a flat bottom square to the axis (a
// drill-point marker: it still marks the point and the direction).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/expected.h"
#include "mesh/tri_mesh.h"
#include "planning/template/pilot_hole.h"

namespace platefit {

// A blind hole is at most this deep below its rim's deepest corner, and at
// least this (one hole across): with less room it is refused.
inline constexpr float kBlindPilotHoleDeepestMm = 6.0f;
inline constexpr float kBlindPilotHoleShallowestMm = 1.5f;
// Between a hole and the template's outside (its side wall or its base) at
// least this much of the solid is left.
inline constexpr float kPilotHoleClearanceMm = 0.8f;

// Why a pilot hole is blind.
enum class BlindReason {
    None,           // it runs through to the base
    Steep,          // its axis turns more than kPilotHoleSteepestDeg from the base's normal
    LeavesSide,     // its axis leaves through the template's side before the base (or too near it)
    MeetsHole,      // through, it would meet another hole through the base before the base
    CrossesTemplate // through, or deeper, its wall ran into another part of the template
};

// The triangles of a pilot hole's wall in a solid, [first, end) (a blind
// hole's bottom the last of them), and how it ends.
struct PilotHoleWall {
    PilotHole hole;
    std::size_t first = 0;
    std::size_t end = 0;
    float blindDepthMm = 0.0f; // along its axis below its rim's deepest corner; 0 when through
    BlindReason blind = BlindReason::None;
    float degreesFromUp = 0.0f; // its axis's angle with the base's normal (pointing into the template)

    // "plate 2's hole 3: blind, 4.0 mm deep: its axis leaves through the
    // template's side" or "plate 1's hole 1: through".
    std::string described() const;
};

// Where a hole through meets the base: its axis's point there, and how far
// from it the hole reaches in the base (its radius over the cosine of its
// angle with the base's normal: the long half of the ellipse it cuts).
struct HoleInBase {
    glm::vec3 centre{0.0f};
    float reach = 0.0f;
};

// The template as the holes' walls see it: the base's normal, its level, its
// outline (the top's outer outline seen along up), and the holes made
// through so far.
struct HoleSurroundings {
    glm::vec3 up{0.0f, 0.0f, 1.0f};
    float baseLevel = 0.0f;
    std::vector<glm::vec3> outline; // corners, in order
    std::vector<HoleInBase> through;
};

// The hole's wall from its rim (a loop of the mesh's vertices on the hole's
// wall, in the order the top runs its edges) down its axis, appended to the
// mesh: through when the hole's depth limit is unset, its axis within
// kPilotHoleSteepestDeg of up, its every rim corner carried down to the
// base lands inside the outline by kPilotHoleClearanceMm and it stays that
// far from the holes through so far in the base (then it is added to them);
// else blind, as deep
// as keeps its bottom that far inside the outline and above the base (in
// steps of half a mm). Through holes' corners on the base, in the rim's
// order, go to onBase (for the base's hole). Fails, naming the hole, when
// not even kBlindPilotHoleShallowestMm has room.
Expected<PilotHoleWall> addPilotHoleWall(TriMesh& mesh, std::span<const std::uint32_t> rim,
                                         const PilotHole& hole, HoleSurroundings& around,
                                         std::vector<std::uint32_t>& onBase);

} // namespace platefit
