// Building a plan's bending templates (see bending_template.h).
#include "planning/template/bending_template.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>

#include "mesh/mesh_topology.h"
#include "mesh/self_intersection.h"
#include "planning/template/base_direction.h"
#include "planning/template/plate_footprint.h"
#include "planning/template/seven_segment.h"
#include "planning/template/template_region.h"

namespace platefit {

namespace {

// Says the templates' stage is done when it goes out of scope, made or refused,
// so a progress line on a terminal ends before the message that follows.
struct TemplatesFinished {
    Progress* progress;
    ~TemplatesFinished() { reportProgress(progress, "templates", 1.0); }
};

// Two triangles cross when each passes through the other's plane by more than
// this: float noise on a mesh 100 mm from the origin is about 1e-5 mm.
constexpr float kCrossingTolerance = 1e-4f; // mm

// The region cut along the margin, its largest piece, trimmed to a height
// field over the base it stands on, and the seat raised on it; ringsKept
// false (the rest unset) when that trimming leaves the bone under the rings
// in pieces.
struct TemplateTop {
    SurfacePatch patch;
    glm::vec3 up{0.0f, 0.0f, 1.0f};
    bool ringsKept = true;
    std::size_t boneHolesFilled = 0; // before the pilot holes were cut (fillBoneHoles)
};

TemplateTop templateTop(const Surface& bone, const std::vector<const std::vector<std::uint32_t>*>& regions,
                        const std::vector<const PlateFootprint*>& footprints, float margin,
                        std::span<const PilotHole> holes, BendingTemplate& made)
{
    SurfacePatch top = regionPatch(bone.mesh(), regions, footprints);
    const PatchValue distance = [&](const glm::vec3& p) { return footprintsDistance(footprints, p); };
    splitAtLevel(top, margin, distance);
    keepBelow(top, margin);
    made.piecesDropped = keepLargestPiece(top);
    constexpr float kFoot = kSeatRimFootMm, kTop = kFoot + kSeatRimRampMm;
    constexpr float kOuterTop = kFoot + kSeatRimWidthMm - kSeatRimRampMm,
                    kOuterFoot = kFoot + kSeatRimWidthMm;
    // Bone that turns past kTopSteepestDeg from every base's normal (the
    // lower border of the mandible under a plate on its body) is left out,
    // but for the bone under the rings and their seats.
    splitAtLevel(top, kOuterFoot, distance);
    const PatchPin underRings = [&](const glm::vec3& p) {
        return std::any_of(footprints.begin(), footprints.end(), [&](const PlateFootprint* footprint) {
            return footprint->discsDistance(p) <= kOuterFoot;
        });
    };
    const TrimmedTop trimmed = standOnBase(top, underRings);
    if (!trimmed.ringsKept) {
        return TemplateTop{{}, {}, false, 0};
    }
    made.areaTrimmedMm2 = trimmed.areaDropped;
    made.steepestDeg = glm::degrees(std::acos(std::clamp(trimmed.direction.leastCosine, -1.0f, 1.0f)));
    openPinches(top);
    for (float level : {kFoot, kTop, kOuterTop}) {
        splitAtLevel(top, level, distance);
    }
    for (std::size_t v = 0; v < top.mesh.positions.size(); ++v) {
        top.mesh.positions[v] += seatRimHeight(top.values[v]) * trimmed.direction.up;
    }
    const std::size_t filled = holes.empty() ? 0 : fillBoneHoles(top.mesh, trimmed.direction.up);
    cutPilotHoles(top, holes);
    return TemplateTop{std::move(top), trimmed.direction.up, true, filled};
}

// The pilot hole's wall the triangle of the solid is part of, if any.
const PilotHoleWall* pilotHoleWallOf(const TemplateSolid& solid, std::uint32_t triangle)
{
    for (const PilotHoleWall& wall : solid.pilotHoles) {
        if (triangle >= wall.first && triangle < wall.end) {
            return &wall;
        }
    }
    return nullptr;
}

// What a triangle of the solid belongs to, for a message.
std::string partOf(const TemplateSolid& solid, std::uint32_t triangle)
{
    if (const PilotHoleWall* wall = pilotHoleWallOf(solid, triangle)) {
        return wall->hole.named();
    }
    if (triangle < solid.topTriangles) {
        return "its top";
    }
    return triangle < solid.wallsFirst ? "the fill of a hole in its top" : "its walls or base";
}

// A pilot hole along the screw axis of each of the plate's holes, cutting the
// top within kPilotHoleReachMm of where the axis meets the bone, if it does
// within twice that of the ring.
void addPilotHoles(const Surface& bone, const TemplatePlate& plate, std::vector<PilotHole>& holes)
{
    for (std::size_t i = 0; i < plate.implant->rings.size(); ++i) {
        const ImplantRing& ring = plate.implant->rings[i];
        PilotHole hole{ring.centre, ring.screwAxis, plate.number, i + 1};
        if (const auto hit = bone.pick({ring.centre, ring.screwAxis, 0.0f, 2.0f * kPilotHoleReachMm})) {
            hole.reachMm = std::max(kPilotHoleReachMm, hit->distance + kPilotHoleReachMm);
        }
        holes.push_back(hole);
    }
}

// Whether the solid is printable, and the pilot hole's wall a crossing runs
// through, when one does.
struct SolidCheck {
    Status status = Done{};
    std::optional<PilotHoleWall> crossingHole;
};

// A shell that is not closed is a defect of the builder; walls that cross the
// top are the bone turning too far from the mean plane for one flat base.
SolidCheck checkSolid(const TemplateSolid& solid)
{
    const ShellCheck shell = checkShell(solid.mesh);
    if (!shell.closedOutward() || shell.components != 1) {
        return {fail("it is not one closed, outward shell (a defect, please report it: " +
                     std::to_string(shell.boundaryEdges) + " open, " +
                     std::to_string(shell.nonManifoldEdges) + " non-manifold, " +
                     std::to_string(shell.misorientedEdges) + " misoriented edges, " +
                     std::to_string(shell.components) + " pieces)"),
                std::nullopt};
    }
    if (const auto crossing = findSelfCrossing(solid.mesh, kCrossingTolerance)) {
        const PilotHoleWall* hole = pilotHoleWallOf(solid, crossing->first);
        hole = hole ? hole : pilotHoleWallOf(solid, crossing->second);
        return {
            fail(partOf(solid, crossing->first) + " passes through " + partOf(solid, crossing->second) +
                 " (triangles " + std::to_string(crossing->first) + " and " +
                 std::to_string(crossing->second) + "): " +
                 (hole ? "the screw's axis runs into another part of the template; a larger --margin may "
                         "keep it clear"
                       : "the bone turns too far from one flat base there; a smaller --margin may keep it "
                         "clear")),
            hole ? std::optional<PilotHoleWall>(*hole) : std::nullopt};
    }
    return {};
}

// Whether the label's triangles cross another of the solid's near them: the
// solid's triangles whose boxes meet the label's box, checked alone (their
// vertices as in the solid, so that the pairs tested are the whole check's).
// A crossing there is one the whole check finds; none there leaves it to decide.
bool labelCrosses(const TemplateSolid& solid)
{
    const TriMesh& mesh = solid.mesh;
    auto boxOf = [&](const glm::uvec3& t) {
        Box box = Box::none();
        for (int i = 0; i < 3; ++i) {
            box.include(mesh.positions[t[i]]);
        }
        return box;
    };
    Box label = Box::none();
    for (std::size_t t = solid.label->first; t < solid.label->end; ++t) {
        label.include(boxOf(mesh.triangles[t]));
    }
    const glm::vec3 slack(kCrossingTolerance);
    TriMesh near;
    near.positions = mesh.positions;
    for (const glm::uvec3& t : mesh.triangles) {
        const Box box = boxOf(t);
        if (glm::all(glm::lessThanEqual(box.min, label.max + slack)) &&
            glm::all(glm::lessThanEqual(label.min - slack, box.max))) {
            near.triangles.push_back(t);
        }
    }
    return findSelfCrossing(near, kCrossingTolerance).has_value();
}

// A template's solid, its check, and whether its label was left out for
// crossing it.
struct CheckedSolid {
    Expected<TemplateSolid> solid;
    SolidCheck checked;
    bool labelCrossed = false;
};

// The solid with its plates' numbers on the wall, split as the wall stands
// or else laid flat; where both make it cross itself, without them. A label
// that crosses the solid near it is left out before the whole check (which
// would fail), so that the check mostly runs once.
CheckedSolid labelledSolid(const TriMesh& top, const glm::vec3& up, float baseMm,
                           std::span<const PilotHole> holes, const std::string& text)
{
    for (const LabelLayout layout : {LabelLayout::AsItStands, LabelLayout::LaidFlat}) {
        auto solid = closeIntoSolid(top, up, baseMm, holes, text, layout);
        if (!solid) {
            return {std::move(solid), {}};
        }
        if (!solid->label || !labelCrosses(*solid)) {
            SolidCheck checked = checkSolid(*solid);
            if (checked.status || !solid->label) {
                return {std::move(solid), std::move(checked), false};
            }
        }
    }
    auto solid = closeIntoSolid(top, up, baseMm, holes);
    SolidCheck checked = solid ? checkSolid(*solid) : SolidCheck{};
    return {std::move(solid), std::move(checked), true};
}

// The solid, its pilot holes made blind, or shallower, one by one while a
// hole's wall runs into another part of it: a hole through becomes blind
// kBlindPilotHoleDeepestMm deep at most, a blind one half as deep, until one
// less than kBlindPilotHoleShallowestMm deep would be needed.
CheckedSolid holedSolid(const TriMesh& top, const glm::vec3& up, float baseMm, std::vector<PilotHole>& holes,
                        const std::string& text)
{
    for (;;) {
        CheckedSolid solid = labelledSolid(top, up, baseMm, holes, text);
        if (!solid.solid || solid.checked.status || !solid.checked.crossingHole) {
            return solid;
        }
        const PilotHoleWall& crossing = *solid.checked.crossingHole;
        const float deepest =
            crossing.blind == BlindReason::None ? kBlindPilotHoleDeepestMm : 0.5f * crossing.blindDepthMm;
        const auto hole = std::find_if(holes.begin(), holes.end(), [&](const PilotHole& h) {
            return h.plate == crossing.hole.plate && h.hole == crossing.hole.hole;
        });
        if (deepest < kBlindPilotHoleShallowestMm || hole == holes.end()) {
            return solid;
        }
        hole->deepestMm = deepest;
    }
}

// The plates, footprints and regions of buildTemplates, by the plate's index.
struct PlateInputs {
    const std::vector<TemplatePlate>& plates;
    const std::vector<PlateFootprint>& footprints;
    const std::vector<std::vector<std::uint32_t>>& regions;
};

// The template of the plates of a group (indices into parts), or why not;
// ringsSplit when trimming its top to one flat base would leave the bone
// under their rings in pieces.
struct GroupTemplate {
    Expected<BendingTemplate> made;
    bool ringsSplit = false;
};

GroupTemplate groupTemplate(const Surface& bone, const PlateInputs& parts,
                            const std::vector<std::size_t>& group, const TemplateOptions& options)
{
    BendingTemplate made;
    std::vector<const std::vector<std::uint32_t>*> groupRegions;
    std::vector<const PlateFootprint*> groupFootprints;
    std::vector<PilotHole> holes;
    for (std::size_t i : group) {
        made.plates.push_back(parts.plates[i].number);
        groupRegions.push_back(&parts.regions[i]);
        groupFootprints.push_back(&parts.footprints[i]);
        if (options.pilotHoles) {
            addPilotHoles(bone, parts.plates[i], holes);
        }
    }
    const std::string named = "the template of " + platesNamed(made.plates);
    TemplateTop top = templateTop(bone, groupRegions, groupFootprints, options.marginMm, holes, made);
    if (!top.ringsKept) {
        return {
            fail(named + ": the bone between its rings turns more than " +
                 std::to_string(int(kTopSteepestDeg)) +
                 " degrees from any one flat base that keeps the bone under them: it would fall in pieces"),
            true};
    }
    CheckedSolid solid =
        holedSolid(top.patch.mesh, top.up, options.baseMm, holes, plateNumbersText(made.plates));
    if (!solid.solid) {
        return {fail(named + ": " + solid.solid.error())};
    }
    if (!solid.checked.status) {
        return {fail(named + " is not printable: " + solid.checked.status.error())};
    }
    made.solid = std::move(*solid.solid);
    made.solid.holesFilled += top.boneHolesFilled;
    made.labelCrossedSolid = !made.solid.label && solid.labelCrossed;
    return {std::move(made)};
}

} // namespace

std::string platesNamed(const std::vector<std::size_t>& numbers)
{
    std::string text = numbers.size() == 1 ? "plate " : "plates ";
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        text += (i == 0 ? "" : ", ") + std::to_string(numbers[i]);
    }
    return text;
}

float seatRimHeight(float distanceMm)
{
    const float fromEdge =
        std::min(distanceMm - kSeatRimFootMm, kSeatRimFootMm + kSeatRimWidthMm - distanceMm);
    return kSeatRimHeightMm * std::clamp(fromEdge / kSeatRimRampMm, 0.0f, 1.0f);
}

Expected<std::vector<BendingTemplate>> buildTemplates(const Surface& bone,
                                                      const std::vector<TemplatePlate>& plates,
                                                      const TemplateOptions& options, Progress* progress)
{
    std::vector<PlateFootprint> footprints;
    std::vector<std::vector<std::uint32_t>> regions;
    for (const TemplatePlate& plate : plates) {
        footprints.push_back(plateFootprint(*plate.plate, *plate.implant));
        regions.push_back(plateRegion(bone, footprints.back(), options.marginMm));
        if (regions.back().empty()) {
            return fail("plate " + std::to_string(plate.number) + " has no bone under it for a template");
        }
    }
    const PlateInputs parts{plates, footprints, regions};
    std::vector<BendingTemplate> templates;
    const std::vector<std::vector<std::size_t>> groups = groupTouchingRegions(bone.mesh(), regions);
    const TemplatesFinished finished{progress}; // the line ends at 1.0 however this returns
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const std::vector<std::size_t>& group = groups[g];
        reportProgress(progress, "templates", double(g) / double(groups.size()));
        GroupTemplate shared = groupTemplate(bone, parts, group, options);
        if (shared.made) {
            templates.push_back(std::move(*shared.made));
            continue;
        }
        if (!shared.ringsSplit || group.size() == 1) {
            return fail(shared.made.error());
        }
        // The bone under the group's plates would fall in pieces on one
        // flat base: a template of each plate's own region instead.
        for (std::size_t i : group) {
            GroupTemplate alone = groupTemplate(bone, parts, {i}, options);
            if (!alone.made) {
                return fail(alone.made.error());
            }
            for (std::size_t j : group) {
                if (j != i) {
                    alone.made->apartFrom.push_back(plates[j].number);
                }
            }
            templates.push_back(std::move(*alone.made));
        }
    }
    std::stable_sort(templates.begin(), templates.end(),
                     [](const BendingTemplate& a, const BendingTemplate& b) {
                         return a.plates.front() < b.plates.front();
                     });
    return templates;
}

} // namespace platefit
