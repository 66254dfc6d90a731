// `platefit place`: one plate on a bone surface, with its STL, a JSON report of
// the geometry and timings, and optionally a plan holding it.
#include <nlohmann/json.hpp>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/input_surface.h"
#include "geometry/file_io.h"
#include "geometry/mesh_topology.h"
#include "geometry/stopwatch.h"
#include "planning/plan.h"
#include "planning/plate_pipeline.h"

namespace platefit {

std::string_view placeUsage()
{
    return R"(usage: platefit place --mesh FILE --plate ARTICLE --center X,Y,Z [options]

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
  --out PLATE.stl     write the plate (binary STL)
  --json REPORT.json  write a report ('-' for standard output): article, center,
                      normal, direction, baseline [{p, n, s}], rings [{center,
                      normal, screw_axis, s}], triangles, closed, volume_mm3,
                      timings_ms; and problem when the plate could not be built
  --save-plan PLAN    write a plan holding the surface and this plate (kept)

exit codes: 0 ok, 2 usage, 3 unreadable input or unwritable output,
            4 placement failed (surface ends, hole, centre far from the surface)
)";
}

namespace {

constexpr std::string_view kName = "place";

nlohmann::json vec3Json(const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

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

nlohmann::json reportJson(const PlannedPlate& plate, const PlateGeometry& geometry, const Bone& bone,
                          const nlohmann::json& timings)
{
    nlohmann::json baseline = nlohmann::json::array();
    for (const BaselineSample& sample : geometry.baseline.samples) {
        baseline.push_back({{"p", vec3Json(sample.p)}, {"n", vec3Json(sample.n)}, {"s", sample.s}});
    }
    nlohmann::json report = {
        {"article", plate.article},
        {"center", vec3Json(geometry.placement.center)},
        {"normal", vec3Json(geometry.placement.normal)},
        {"direction", vec3Json(geometry.placement.direction)},
        {"angle_deg", angleOfDirection(geometry.placement.normal, geometry.placement.direction)},
        {"method", methodName(plate.method)},
        {"accuracy", plate.accuracy},
        {"baseline", baseline},
        {"surface_triangles", bone.mesh().triangles.size()},
        {"timings_ms", timings},
    };
    if (!geometry.problem.empty()) {
        report["problem"] = geometry.problem;
    }
    // The plate's fields are there even when it could not be built (no rings, no shell).
    nlohmann::json rings = nlohmann::json::array();
    report["triangles"] = 0;
    report["closed"] = false;
    report["volume_mm3"] = 0.0;
    if (geometry.implant) {
        for (const ImplantRing& ring : geometry.implant->rings) {
            rings.push_back({{"center", vec3Json(ring.center)},
                             {"normal", vec3Json(ring.normal)},
                             {"screw_axis", vec3Json(ring.screwAxis)},
                             {"s", ring.s}});
        }
        const ShellCheck check = checkShell(geometry.implant->shell);
        report["triangles"] = geometry.implant->shell.triangles.size();
        report["closed"] = check.closedOutward();
        report["volume_mm3"] = check.volume;
    }
    report["rings"] = rings;
    return report;
}

Status writeReport(const std::string& path, const nlohmann::json& report, CliStreams& io)
{
    if (path == "-") {
        io.out << report.dump(2) << '\n';
        return Done{};
    }
    return writeFileAtomically(path, report.dump(2) + "\n");
}

Status savePlatePlan(const std::string& path, const Bone& bone, const PlaceRequest& request,
                     const PlateGeometry& geometry)
{
    Plan plan;
    recordBone(plan, bone);
    PlannedPlate plate = request.plate;
    plate.center = geometry.placement.center;
    plate.direction = geometry.placement.direction;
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
    const PlateGeometry geometry = computePlate(*bone->surface, *catalog, request->plate, true);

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
        const nlohmann::json timings = {{"load", bone->readMs},
                                        {"bvh", bone->bvhMs},
                                        {"snap", geometry.timings.snap},
                                        {"baseline", geometry.timings.baseline},
                                        {"implant", geometry.timings.implant},
                                        {"write", writeMs},
                                        {"total", total.elapsedMs()}};
        if (Status status = writeReport(*json, reportJson(request->plate, geometry, *bone, timings), io);
            !status && written) {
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
           << geometry.implant->rings.size() << " rings, baseline " << geometry.timings.baseline
           << " ms, implant " << geometry.timings.implant << " ms\n";
    return ExitOk;
}

} // namespace platefit
