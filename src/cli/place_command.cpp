// `platefit place`: one plate on a bone surface, with its STL, a JSON report of
// the geometry and timings, and optionally a plan holding it.
#include <nlohmann/json.hpp>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/input_surface.h"
#include "cli/json_output.h"
#include "geometry/file_io.h"
#include "geometry/stopwatch.h"
#include "planning/plan.h"
#include "planning/plate_pipeline.h"
#include "planning/plate_report.h"

namespace platefit {

std::string_view placeUsage()
{
    return R"(usage: platefit place --mesh FILE --plate ARTICLE --center X,Y,Z [--center-on-gap] [options]

Places one plate on the bone surface in FILE (.stl or .obj, mm) and builds it.
The centre is snapped to the nearest surface point.

  --mesh FILE         the bone surface, or a CT volume (with --iso)
  --scale S           multiply the surface's coordinates by S (e.g. 1000 for metres;
                      0.001 to 1000)
  --ras               the surface file is in RAS (+x right, +y anterior): mirrored in
                      x and y into platefit's LPS (+x the patient's left, +y posterior)
  --iso VALUE         a CT volume's bone threshold: a number, bone (300 HU) or dense-bone
  --step K            a CT volume's voxel step (1 to 8, default 1)  --all-pieces  keep every piece
  --plate ARTICLE     a plate of the catalog (see 'platefit plates')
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
  --json REPORT.json  write a report ('-' for standard output): article, center,
                      normal, direction, angle_deg, method, accuracy, shift_mm,
                      baseline [{p, n, s}], rings [{center, normal, screw_axis, s,
                      on_bone, gap_mm, bone_thickness_mm, screw_mm}], bridges
                      [{bend_deg, inplane_deg, twist_deg}], spans [{from_s, to_s}],
                      fit {max_gap_mm, mean_gap_mm, max_penetration_mm,
                      area_within_0_5mm, area_within_1_5mm, verdict, reasons},
                      triangles, closed, volume_mm3, surface_triangles,
                      timings_ms {load, bvh, snap, baseline, implant, fit, write,
                      total}; problem when the plate could not be built, warning
                      when a gap to centre on was asked for and there is none
  --save-plan PLAN    write a plan holding the surface and this plate (kept; a
                      plate centred on a gap keeps its shift along the path)

exit codes: 0 ok, 2 usage, 3 unreadable input or unwritable output,
            4 placement failed (surface ends, hole, centre far from the surface)
)";
}

namespace {

constexpr std::string_view kName = "place";

struct PlaceRequest {
    SurfaceSource source;
    PlannedPlate plate;
    float angle = 0.0f;
};

Expected<PlaceRequest> readRequest(const Arguments& arguments, const Catalog& catalog)
{
    PlaceRequest request;
    auto source = surfaceSourceFrom(arguments);
    if (!source) {
        return Error{source.error()};
    }
    auto article = arguments.required("plate");
    if (!article) {
        return Error{article.error()};
    }
    auto center = arguments.vec3("center", limits::kCoordinateMm);
    if (!center) {
        return Error{center.error()};
    }
    auto angle = arguments.number("angle", 0.0f, limits::kAngleDeg);
    if (!angle) {
        return Error{angle.error()};
    }
    auto accuracy = arguments.number("accuracy", request.plate.accuracy, limits::kAccuracyMm);
    if (!accuracy) {
        return Error{accuracy.error()};
    }
    if (!catalog.find(*article)) {
        std::string known;
        for (const PlateSpec& plate : catalog.plates()) {
            known += (known.empty() ? "" : ", ") + plate.article;
        }
        return fail("--plate: unknown plate '" + *article + "' (the catalog has " + known + ")");
    }
    if (const std::string* method = arguments.value("method")) {
        const auto parsed = parseMethod(*method);
        if (!parsed) {
            return fail("--method: expected walk or cascade, got '" + *method + "'");
        }
        request.plate.method = *parsed;
    }
    request.source = *source;
    request.plate.article = *article;
    request.plate.center = *center;
    request.plate.accuracy = *accuracy;
    request.plate.kept = true;
    request.angle = *angle;
    return request;
}

Status savePlatePlan(const std::string& path, const Bone& bone, const PlaceRequest& request,
                     const PlateGeometry& geometry)
{
    Plan plan;
    recordBone(plan, bone);
    PlannedPlate plate = request.plate;
    plate.center = geometry.placement.center;
    plate.direction = geometry.placement.direction;
    plate.shift = geometry.shift;
    plan.plates.push_back(plate);
    return savePlan(plan, path);
}

} // namespace

int runPlace(std::span<const std::string> words, CliStreams& io)
{
    const Stopwatch total;
    const auto arguments = Arguments::parse(words, withSurfaceOptions({{"plate", true},
                                                                       {"center", true},
                                                                       {"angle", true},
                                                                       {"method", true},
                                                                       {"accuracy", true},
                                                                       {"center-on-gap", false},
                                                                       {"out", true},
                                                                       {"json", true},
                                                                       {"save-plan", true}}));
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
    const auto bone = loadBone(request->source);
    if (!bone) {
        return commandError(io, kName, ExitBadInput, bone.error());
    }
    printLoadWarnings(bone->report, io.err);
    // The angle is measured about the normal where the centre lands, so snap first.
    const auto snapped = placeOnSurface(*bone->surface, request->plate.center, {1.0f, 0.0f, 0.0f});
    if (!snapped) {
        return commandError(io, kName, ExitPlacementFailed, snapped.error());
    }
    request->plate.center = snapped->center;
    request->plate.direction = directionFromAngle(snapped->normal, request->angle);
    const PlateGeometry geometry = computePlate(*bone->surface, *catalog, request->plate,
                                                PlateRequest{true, arguments->flag("center-on-gap")});
    if (!geometry.warning.empty()) {
        io.err << "platefit " << kName << ": warning: " << geometry.warning << '\n';
    }

    const Stopwatch writing;
    Status written = Done{};
    if (const std::string* out = arguments->value("out"); out && geometry.implant) {
        written = writeStl(*out, geometry.implant->shell);
    }
    if (const std::string* plan = arguments->value("save-plan"); plan && written && geometry.implant) {
        written = savePlatePlan(*plan, *bone, *request, geometry);
    }
    const double writeMs = writing.elapsedMs();
    if (const std::string* json = arguments->value("json")) {
        nlohmann::json report = plateReport(request->plate, geometry);
        report["surface_triangles"] = bone->mesh().triangles.size();
        nlohmann::json& timings = report["timings_ms"];
        timings["load"] = bone->readMs;
        timings["bvh"] = bone->bvhMs;
        timings["write"] = writeMs;
        timings["total"] = total.elapsedMs();
        if (Status status = writeJsonOutput(*json, report, io); !status && written) {
            written = status;
        }
    }
    if (!geometry.problem.empty()) {
        return commandError(io, kName, ExitPlacementFailed, request->plate.article + ": " + geometry.problem);
    }
    if (!written) {
        return commandError(io, kName, ExitBadInput, written.error());
    }
    io.err << request->plate.article << ": " << geometry.implant->shell.triangles.size() << " triangles, "
           << geometry.implant->rings.size() << " rings, " << verdictName(geometry.fit->verdict)
           << ", baseline " << geometry.timings.baseline << " ms, implant " << geometry.timings.implant
           << " ms, fit " << geometry.timings.fit << " ms\n";
    return ExitOk;
}

} // namespace platefit
