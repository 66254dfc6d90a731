// `platefit place`: one plate on a bone surface (or, with a fracture line, the
// plate across it and its parallel partner; place_fracture.h), with its STL, a
// JSON report of the geometry, fit and timings, and optionally a plan holding it.
#include <algorithm>

#include <nlohmann/json.hpp>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/detail/input_surface.h"
#include "cli/detail/json_output.h"
#include "cli/detail/place_fracture.h"
#include "core/file_formats.h"
#include "core/file_io.h"
#include "core/stopwatch.h"
#include "mesh/tri_mesh.h"
#include "planning/fragments/fragments.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/pipeline/plate_report.h"
#include "planning/plan/plan.h"

namespace platefit {

std::string_view placeUsage()
{
    static const std::string usage =
        R"(usage: platefit place --mesh FILE --plate ID --center X,Y,Z [--center-on-gap] [options]

Places one plate on the bone surface in FILE ()" +
        endingsOf(FileKind::Mesh, ", ", " or ") + R"(, mm) and builds it.
The centre is snapped to the nearest surface point.

)" + surfaceOptionsHelp() +
        R"(  --plate ID          a plate of the catalog by its id or article number (see
                      'platefit plates')
  --offset MM         the compression bend: the plate's middle (over the fracture
                      line it crosses, or its own middle) stands MM off the bone,
                      its end holes on it (0 to 2, default 0)
  --center X,Y,Z      where the plate's centre should sit, mm (each within 10 m)
  --angle DEG         the plate's axis, degrees counter-clockwise about the surface
                      normal from normalize(N x Z) (X when N is along Z); default 0
  --method M          baseline method: walk (default) or cascade
  --accuracy MM       baseline sample spacing, 0.1 to 5, default 1.0
  --center-on-gap     slide the plate along its path until the middle of the
                      widest gap (span) under it lies at the plate's middle
                      (between its middle holes); with no gap it warns "no gap
                      under the plate" and places the plate as given
  --out PLATE.stl     write the plate (binary STL)
  --json REPORT.json  write a report ('-' for standard output): plate (its id),
                      article (null when it has none), center, normal,
                      direction, angle_deg, method, accuracy, shift_mm, offset_mm,
                      baseline [{p, n, s}], rings [{center, normal, screw_axis, s,
                      on_bone, gap_mm, bone_thickness_mm, screw_mm}], bridges
                      [{bend_deg, inplane_deg, twist_deg}], spans [{from_s, to_s}],
                      fit {max_gap_mm, mean_gap_mm, max_penetration_mm,
                      area_within_0_5mm, area_within_1_5mm, verdict, reasons,
                      holes_per_side [left, right] across a fracture line,
                      screws_per_fragment [{fragment, screws}] on a bone of
                      several fragments},
                      triangles, closed, volume_mm3, surface_triangles,
                      timings_ms {load, bvh, snap, baseline, implant, invariants,
                      fit, write, total}; problem when the plate could not be
                      built, and defect (the invariant it broke) when it was
                      built but is not a physical plate; warning
                      when a gap to centre on was asked for and there is none;
                      with a fracture line, fracture {points, length_mm, warnings}
                      and parallel (the second plate's report)
  --save-plan PLAN    write a plan holding the surface and this plate (kept; a
                      plate centred on a gap keeps its shift along the path), and
                      the fracture line with the plates that cross it
  --across X,Y,Z:X,Y,Z[:...]
                      a fracture line (at most 1000 points, each within 10 m;
                      snapped to the bone and traced on it);
                      the plate is centred on it where it passes nearest --center
                      (at its middle without --center), aimed perpendicular to it,
                      and centred on the gap under it; no --angle
  --fracture X,Y,Z:X,Y,Z[:...]
                      a fracture line only recorded: the plate is placed as given
                      and its holes are counted on each side of the line
  --parallel MM       a second plate of the same model across the line, MM (5 to
                      100, negative: toward the line's first point) along it;
                      --out holds both, the report's "parallel" the second's

exit codes: 0 ok, 2 usage, 3 unreadable input or unwritable output,
            4 placement failed (surface ends, hole, centre far from the surface,
              or the plate built is not a physical plate: a defect of the builder)
)";
    return usage;
}

namespace {

constexpr std::string_view kName = "place";

struct PlaceRequest {
    SurfaceSource source;
    PlannedPlate plate;
    float angle = 0.0f;
    bool centreGiven = true; // --center is optional with --across
    std::optional<FractureRequest> fracture;
};

Expected<PlaceRequest> readRequest(const Arguments& arguments, const Catalog& catalog)
{
    PlaceRequest request;
    auto source = surfaceSourceFrom(arguments);
    if (!source) {
        return Error{source.error()};
    }
    auto name = arguments.required("plate");
    if (!name) {
        return Error{name.error()};
    }
    auto fracture = readFractureRequest(arguments);
    if (!fracture) {
        return Error{fracture.error()};
    }
    request.centreGiven = arguments.value("center") || !(*fracture && (*fracture)->placeAcross);
    auto centre = request.centreGiven ? arguments.vec3("center", limits::kCoordinateMm)
                                      : Expected<glm::vec3>(glm::vec3(0.0f));
    if (!centre) {
        return Error{centre.error()};
    }
    auto angle = arguments.number("angle", 0.0f, limits::kAngleDeg);
    if (!angle) {
        return Error{angle.error()};
    }
    auto accuracy = arguments.number("accuracy", request.plate.accuracy, limits::kAccuracyMm);
    if (!accuracy) {
        return Error{accuracy.error()};
    }
    auto offset = arguments.number("offset", request.plate.offsetMm, limits::kCompressionOffsetMm);
    if (!offset) {
        return Error{offset.error()};
    }
    // By id or article; the plan and the report name it by its id.
    const PlateSpec* plate = catalog.find(*name);
    if (!plate) {
        std::string known;
        for (const PlateSpec& listed : catalog.plates()) {
            known += (known.empty() ? "" : ", ") + listed.id;
        }
        return fail("--plate: unknown plate '" + *name + "' (the catalog has " + known + ")");
    }
    if (const std::string* method = arguments.value("method")) {
        const auto parsed = parseMethod(*method);
        if (!parsed) {
            return fail("--method: expected walk or cascade, got '" + *method + "'");
        }
        request.plate.method = *parsed;
    }
    request.source = *source;
    request.plate.id = plate->id;
    request.plate.offsetMm = *offset;
    request.plate.centre = *centre;
    request.plate.accuracy = *accuracy;
    request.plate.kept = true;
    request.angle = *angle;
    request.fracture = std::move(*fracture);
    return request;
}

// The plate's names and offset in its report: "plate" its id, "article" the
// vendor's number (null when it has none; the report's "article" held the id
// before, which a straight plate's article still is), "offset_mm".
void addPlateNames(nlohmann::json& report, const PlannedPlate& planned, const Catalog& catalog)
{
    const PlateSpec* plate = catalog.find(planned.id);
    report["plate"] = planned.id;
    report["article"] = plate && plate->article ? nlohmann::json(*plate->article) : nlohmann::json(nullptr);
    report["offset_mm"] = planned.offsetMm;
}

// One plate's report (plate_report.h) with what only the command knows.
nlohmann::json reportJson(const PlannedPlate& plate, const PlateGeometry& geometry, const Bone& bone,
                          const Catalog& catalog, const nlohmann::json& timings)
{
    nlohmann::json report = plateReport(plate, geometry);
    addPlateNames(report, plate, catalog);
    report["surface_triangles"] = bone.mesh().triangles.size();
    report["timings_ms"].update(timings);
    return report;
}

// The plates to build: the one asked for, or those its fracture line places.
Expected<FracturePlacement> platesToBuild(const Surface& surface, const Catalog& catalog,
                                          const PlaceRequest& request)
{
    if (!request.fracture) {
        return FracturePlacement{{}, {}, {{request.plate, false}}};
    }
    return placeWithFracture(surface, catalog.path().maxSpan, *request.fracture, request.plate,
                             request.centreGiven);
}

// The plates where they were built (snapped, aimed), with the line they cross.
Status savePlatePlan(const std::string& path, const Bone& bone, const FracturePlacement& placement,
                     const std::vector<PlateGeometry>& built)
{
    Plan plan;
    recordBone(plan, bone);
    for (std::size_t i = 0; i < built.size(); ++i) {
        PlannedPlate plate = placement.plates[i].plate;
        plate.centre = built[i].placement.centre;
        plate.direction = built[i].placement.direction;
        plate.shift = built[i].shift;
        plan.plates.push_back(plate);
    }
    if (!placement.lines.empty()) {
        plan.fractures.push_back(placement.fracture);
    }
    return savePlan(plan, path);
}

// ", 2 holes on bone left of fracture 1, 2 right" for a plate across a line.
std::string sidesNote(const PlateGeometry& geometry)
{
    if (!geometry.fit || !geometry.fit->fracture) {
        return "";
    }
    const FractureSides& sides = *geometry.fit->fracture;
    return ", " + std::to_string(sides.left) + " holes on bone left of fracture " +
           std::to_string(sides.line + 1) + ", " + std::to_string(sides.right) + " right";
}

} // namespace

int runPlace(std::span<const std::string> words, CliStreams& io)
{
    const Stopwatch total;
    std::vector<OptionSpec> options{
        {"plate", true},  {"center", true},         {"angle", true}, {"method", true}, {"accuracy", true},
        {"offset", true}, {"center-on-gap", false}, {"out", true},   {"json", true},   {"save-plan", true}};
    options.insert(options.end(), kFractureOptions.begin(), kFractureOptions.end());
    const auto arguments = Arguments::parse(words, withSurfaceOptions(options));
    if (!arguments) {
        return usageError(io, kName, arguments.error());
    }
    const auto catalog = Catalog::builtin();
    if (!catalog) {
        return commandError(io, kName, ExitBadInput, catalog.error());
    }
    auto request = readRequest(*arguments, *catalog);
    if (!request) {
        return usageError(io, kName, request.error());
    }
    const auto bone = loadBone(request->source, io.progress);
    if (!bone) {
        return commandError(io, kName, ExitBadInput, bone.error());
    }
    printLoadWarnings(bone->report, io.err);
    // The angle is measured about the normal where the centre lands, so snap first.
    if (request->centreGiven) {
        const auto snapped = placeOnSurface(*bone->surface, request->plate.centre, {1.0f, 0.0f, 0.0f},
                                            0.5f * catalog->path().maxSpan);
        if (!snapped) {
            return commandError(io, kName, ExitPlacementFailed, snapped.error());
        }
        request->plate.centre = snapped->centre;
        request->plate.direction = directionFromAngle(snapped->normal, request->angle);
    }
    const auto placement = platesToBuild(*bone->surface, *catalog, *request);
    if (!placement) {
        return commandError(io, kName, ExitPlacementFailed, placement.error());
    }
    for (const FractureLine& line : placement->lines) {
        for (const std::string& warning : line.warnings) {
            io.err << "platefit " << kName << ": warning: " << warning << '\n';
        }
    }
    std::vector<PlateGeometry> built;
    TriMesh shells;
    // On a bone of several fragments, the fits count the screws in each.
    const std::vector<std::uint32_t> fragmentOf =
        fragmentNumbers(findFragments(bone->mesh()), bone->mesh().triangles.size());
    for (const PlacePlate& plate : placement->plates) {
        const bool centreOnGap = plate.centreOnGap || arguments->flag("center-on-gap");
        built.push_back(computePlate(*bone->surface, *catalog, plate.plate,
                                     PlateRequest{true, centreOnGap, &placement->lines, true, fragmentOf}));
        if (built.back().implant) {
            appendMesh(shells, built.back().implant->shell);
        }
        if (!built.back().warning.empty()) {
            io.err << "platefit " << kName << ": warning: " << (built.size() > 1 ? "parallel plate: " : "")
                   << built.back().warning << '\n';
        }
    }
    const bool allBuilt =
        std::all_of(built.begin(), built.end(), [](const PlateGeometry& g) { return g.implant.has_value(); });
    const PlateGeometry& geometry = built.front();

    const Stopwatch writing;
    Status written = Done{};
    if (const std::string* out = arguments->value("out"); out && allBuilt) {
        written = writeStl(*out, shells);
    }
    if (const std::string* plan = arguments->value("save-plan"); plan && written && allBuilt) {
        written = savePlatePlan(*plan, *bone, *placement, built);
    }
    const double writeMs = writing.elapsedMs();
    if (const std::string* json = arguments->value("json")) {
        const nlohmann::json timings = {
            {"load", bone->readMs}, {"bvh", bone->bvhMs}, {"write", writeMs}, {"total", total.elapsedMs()}};
        nlohmann::json report = reportJson(placement->plates[0].plate, geometry, *bone, *catalog, timings);
        addFractureReport(report, *placement, built);
        if (report.contains("parallel")) {
            addPlateNames(report["parallel"], placement->plates[1].plate, *catalog);
        }
        if (Status status = writeJsonOutput(*json, report, io); !status && written) {
            written = status;
        }
    }
    for (std::size_t i = 0; i < built.size(); ++i) {
        const std::string name = (i == 0 ? "" : "parallel plate ") + placement->plates[i].plate.id;
        if (!built[i].problem.empty()) {
            // A plate that is not physical is named by its problem already.
            const std::string said = !built[i].defect ? name + ": " + built[i].problem
                                     : i == 0         ? built[i].problem
                                                      : "parallel plate: " + built[i].problem;
            return commandError(io, kName, ExitPlacementFailed, said);
        }
    }
    if (!written) {
        return commandError(io, kName, ExitBadInput, written.error());
    }
    for (std::size_t i = 0; i < built.size(); ++i) {
        const PlateGeometry& plate = built[i];
        io.err << (i == 0 ? "" : "parallel plate ") << placement->plates[i].plate.id << ": "
               << plate.implant->shell.triangles.size() << " triangles, " << plate.implant->rings.size()
               << " rings, " << verdictName(plate.fit->verdict) << ", baseline " << plate.timings.baseline
               << " ms, implant " << plate.timings.implant << " ms, invariants " << plate.timings.invariants
               << " ms, fit " << plate.timings.fit << " ms" << sidesNote(plate) << '\n';
    }
    return ExitOk;
}

} // namespace platefit
