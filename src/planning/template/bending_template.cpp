// Building a plan's bending templates (see bending_template.h).
#include "planning/template/bending_template.h"

#include <algorithm>
#include <string>

#include "mesh/mesh_topology.h"
#include "mesh/self_intersection.h"
#include "planning/template/plate_footprint.h"
#include "planning/template/seven_segment.h"
#include "planning/template/template_region.h"

namespace platefit {

namespace {

// Two triangles cross when each passes through the other's plane by more than
// this: float noise on a mesh 100 mm from the origin is about 1e-5 mm.
constexpr float kCrossingTolerance = 1e-4f; // mm

// The top keeps the bone facing within about 78 degrees of its mean plane's
// normal, so that walls straight down from its outline pass under it.
constexpr float kSteepestCosine = 0.5f;
constexpr int kFacingPasses = 2;

std::string platesNamed(const std::vector<std::size_t>& numbers)
{
    std::string text = numbers.size() == 1 ? "plate " : "plates ";
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        text += (i == 0 ? "" : ", ") + std::to_string(numbers[i]);
    }
    return text;
}

// The region cut along the margin, its largest piece, and the seat raised on it.
SurfacePatch templateTop(const Surface& bone, const std::vector<const std::vector<std::uint32_t>*>& regions,
                         const std::vector<const PlateFootprint*>& footprints, float margin,
                         std::span<const PilotHole> holes, std::size_t& piecesDropped)
{
    SurfacePatch top = regionPatch(bone.mesh(), regions, footprints);
    const PatchValue distance = [&](const glm::vec3& p) { return footprintsDistance(footprints, p); };
    splitAtLevel(top, margin, distance);
    keepBelow(top, margin);
    piecesDropped = keepLargestPiece(top);
    // Bone turned away from the mean plane (the lower border of the mandible
    // under a plate on its body) would overhang the walls: it is left out, and
    // the mean plane found again without it.
    for (int pass = 0; pass < kFacingPasses; ++pass) {
        keepFacing(top, meanNormal(top.mesh), kSteepestCosine);
        piecesDropped += keepLargestPiece(top);
    }
    openPinches(top);
    constexpr float kFoot = kSeatRimFootMm, kTop = kFoot + kSeatRimRampMm;
    constexpr float kOuterTop = kFoot + kSeatRimWidthMm - kSeatRimRampMm,
                    kOuterFoot = kFoot + kSeatRimWidthMm;
    for (float level : {kFoot, kTop, kOuterTop, kOuterFoot}) {
        splitAtLevel(top, level, distance);
    }
    for (std::size_t v = 0; v < top.mesh.positions.size(); ++v) {
        top.mesh.positions[v] += seatRimHeight(top.values[v]) * top.mesh.normals[v];
    }
    cutPilotHoles(top, holes);
    return top;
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
    return triangle < solid.topTriangles ? "its top" : "its walls or base";
}

// A pilot hole along the screw axis of each of the plate's holes.
void addPilotHoles(const TemplatePlate& plate, std::vector<PilotHole>& holes)
{
    for (std::size_t i = 0; i < plate.implant->rings.size(); ++i) {
        const ImplantRing& ring = plate.implant->rings[i];
        holes.push_back({ring.centre, ring.screwAxis, plate.number, i + 1});
    }
}

// A shell that is not closed is a defect of the builder; walls that cross the
// top are the bone turning too far from the mean plane for one flat base.
Status checkSolid(const TemplateSolid& solid)
{
    const ShellCheck shell = checkShell(solid.mesh);
    if (!shell.closedOutward() || shell.components != 1) {
        return fail("it is not one closed, outward shell (a defect, please report it: " +
                    std::to_string(shell.boundaryEdges) + " open, " + std::to_string(shell.nonManifoldEdges) +
                    " non-manifold, " + std::to_string(shell.misorientedEdges) + " misoriented edges, " +
                    std::to_string(shell.components) + " pieces)");
    }
    if (const auto crossing = findSelfCrossing(solid.mesh, kCrossingTolerance)) {
        const bool hole = pilotHoleWallOf(solid, crossing->first) || pilotHoleWallOf(solid, crossing->second);
        return fail(partOf(solid, crossing->first) + " passes through " + partOf(solid, crossing->second) +
                    " (triangles " + std::to_string(crossing->first) + " and " +
                    std::to_string(crossing->second) + "): " +
                    (hole ? "the screw's axis runs into another part of the template; a larger --margin may "
                            "keep it clear"
                          : "the bone turns too far from one flat base there; a smaller --margin may keep it "
                            "clear"));
    }
    return Done{};
}

} // namespace

float seatRimHeight(float distanceMm)
{
    const float fromEdge =
        std::min(distanceMm - kSeatRimFootMm, kSeatRimFootMm + kSeatRimWidthMm - distanceMm);
    return kSeatRimHeightMm * std::clamp(fromEdge / kSeatRimRampMm, 0.0f, 1.0f);
}

Expected<std::vector<BendingTemplate>>
buildTemplates(const Surface& bone, const std::vector<TemplatePlate>& plates, const TemplateOptions& options)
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
    std::vector<BendingTemplate> templates;
    for (const std::vector<std::size_t>& group : groupTouchingRegions(bone.mesh(), regions)) {
        BendingTemplate made;
        std::vector<const std::vector<std::uint32_t>*> groupRegions;
        std::vector<const PlateFootprint*> groupFootprints;
        std::vector<PilotHole> holes;
        for (std::size_t i : group) {
            made.plates.push_back(plates[i].number);
            groupRegions.push_back(&regions[i]);
            groupFootprints.push_back(&footprints[i]);
            if (options.pilotHoles) {
                addPilotHoles(plates[i], holes);
            }
        }
        const SurfacePatch top =
            templateTop(bone, groupRegions, groupFootprints, options.marginMm, holes, made.piecesDropped);
        // The plates' numbers on the wall; where they make the solid cross
        // itself, the template is made without them.
        auto solid = closeIntoSolid(top.mesh, options.baseMm, holes, plateNumbersText(made.plates));
        if (solid && solid->label && !checkSolid(*solid)) {
            solid = closeIntoSolid(top.mesh, options.baseMm, holes);
        }
        if (!solid) {
            return fail("the template of " + platesNamed(made.plates) + ": " + solid.error());
        }
        if (Status checked = checkSolid(*solid); !checked) {
            return fail("the template of " + platesNamed(made.plates) +
                        " is not printable: " + checked.error());
        }
        made.solid = std::move(*solid);
        templates.push_back(std::move(made));
    }
    return templates;
}

} // namespace platefit
