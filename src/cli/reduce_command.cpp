// `platefit reduce`: a fragment of the bone moved back into place, by hand
// (--move) or by registering it onto the mirror image of the other side
// (--align-mirror), written as the reduced bone, a report and a plan.
#include <iomanip>
#include <optional>
#include <sstream>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/detail/input_surface.h"
#include "cli/detail/json_output.h"
#include "cli/detail/split_option.h"
#include "core/stopwatch.h"
#include "planning/bone/outer_pick.h"
#include "planning/fragments/fragment_poses.h"
#include "planning/fragments/mirror_alignment.h"
#include "planning/fragments/mirror_plane.h"
#include "planning/pipeline/exit_codes.h"
#include "planning/plan/plan.h"

namespace platefit {

std::string_view reduceUsage()
{
    static const std::string usage =
        R"(usage: platefit reduce --mesh FILE [--fragment K | --fragment-at X,Y,Z]
                       [--move RX,RY,RZ,TX,TY,TZ] [--align-mirror]
                       [--mirror-plane auto|X,Y,Z:NX,NY,NZ|A:B:C] [--split X,Y,Z:X,Y,Z[:...]]
                       [--out REDUCED.stl] [--json R.json] [--save-plan PLAN.json]

Moves one fragment of the bone (see 'platefit fragments') back into place and
writes the reduced bone: every fragment, the moved one in its new place.

)" + surfaceOptionsHelp() + splitOptionHelp() +
        R"(  --fragment K        the fragment numbered K by 'platefit fragments' (1: the largest)
  --fragment-at X,Y,Z the fragment whose surface lies nearest the point (mm)
  --move RX,RY,RZ,TX,TY,TZ
                      turn the fragment about its centre by RX, then RY, then RZ
                      degrees about the x, y and z axes (each -180 to 180), then
                      move it by TX,TY,TZ mm
  --align-mirror      then register it rigidly onto the mirror image of the rest
                      of the bone across the mid-sagittal plane (point-to-plane
                      ICP, the farthest 20% of pairs left out), from where it stands
  --mirror-plane auto|X,Y,Z:NX,NY,NZ|A:B:C
                      the mid-sagittal plane: found by registering the bone's
                      mirror image onto it (auto, the default with --align-mirror),
                      through the point X,Y,Z with normal NX,NY,NZ, or through
                      three points (nasion, say, and two more on the midline)
  --out REDUCED.stl   the reduced bone (binary STL; --ascii for ASCII)
  --json R.json       mirror_plane {point, normal, rms_mm}, fragments [{index,
                      triangles, selected, transform (4x4 row-major, mm: from where
                      it is to where it goes), rmse_mm (of the alignment; null
                      without), motion_mm (of its centre), motion_deg}],
                      timings_ms {load, fragments, mirror_plane, align, write};
                      '-' for standard output
  --save-plan PLAN    a plan of the bone with the fragment moved (no plates yet),
                      and the --split line that splits it: the viewer opens it on
                      the reduced bone

At least one of --out, --json and --save-plan. Coordinates are LPS mm.

exit codes: 0 ok, 2 usage, 3 unreadable surface or unwritable output,
            4 the alignment or the mirror plane failed (the message says why)
)";
    return usage;
}

namespace {

constexpr std::string_view kName = "reduce";

struct Timings {
    double load = 0.0, fragments = 0.0, mirrorPlane = 0.0, align = 0.0, write = 0.0;
};

struct PlaneResult {
    MirrorPlane plane;
    std::optional<double> rmsMm; // found by registration
};

// --mirror-plane X,Y,Z:NX,NY,NZ (a point and the normal) or A:B:C (three
// points on it); nothing for auto or when it is not given.
Expected<std::optional<MirrorPlane>> givenMirrorPlane(const Arguments& arguments)
{
    const std::string* given = arguments.value("mirror-plane");
    if (!given || *given == "auto") {
        return std::optional<MirrorPlane>();
    }
    const auto points = arguments.points("mirror-plane", limits::kCoordinateMm);
    if (!points || points->size() < 2 || points->size() > 3) {
        return fail("--mirror-plane: expected auto, X,Y,Z:NX,NY,NZ (a point and a normal) or three points "
                    "X,Y,Z:X,Y,Z:X,Y,Z, got '" +
                    *given + "'");
    }
    const glm::dvec3 a((*points)[0]);
    const glm::dvec3 normal = points->size() == 2
                                  ? glm::dvec3((*points)[1])
                                  : glm::cross(glm::dvec3((*points)[1]) - a, glm::dvec3((*points)[2]) - a);
    auto plane = mirrorPlaneThrough(a, normal);
    if (!plane) {
        return fail("--mirror-plane: " + plane.error());
    }
    return std::optional<MirrorPlane>(*plane);
}

// The plane given, or found (auto, or --align-mirror with none given); nothing when none is asked for.
Expected<std::optional<PlaneResult>> mirrorPlaneOf(const Arguments& arguments,
                                                   const std::optional<MirrorPlane>& given,
                                                   const Surface& bone, double& elapsedMs)
{
    if (given) {
        return std::optional<PlaneResult>(PlaneResult{*given, std::nullopt});
    }
    if (!arguments.value("mirror-plane") && !arguments.flag("align-mirror")) {
        return std::optional<PlaneResult>();
    }
    const Stopwatch clock;
    auto found = findMirrorPlane(bone);
    elapsedMs = clock.elapsedMs();
    if (!found) {
        return Error{found.error()};
    }
    return std::optional<PlaneResult>(PlaneResult{found->plane, found->rmsMm});
}

// --fragment or --fragment-at, as an index into fragments; nothing when neither is given.
Expected<std::optional<std::size_t>> selectedFragment(const Arguments& arguments, const Surface& bone,
                                                      const std::vector<Fragment>& fragments)
{
    if (arguments.value("fragment")) {
        const auto number = arguments.integer("fragment", 1, limits::kFragmentNumber);
        if (!number) {
            return Error{number.error()};
        }
        if (std::size_t(*number) > fragments.size()) {
            return fail("--fragment " + std::to_string(*number) + ": the bone has " +
                        std::to_string(fragments.size()) +
                        (fragments.size() == 1 ? " fragment" : " fragments"));
        }
        return std::optional<std::size_t>(std::size_t(*number) - 1);
    }
    if (arguments.value("fragment-at")) {
        const auto point = arguments.vec3("fragment-at", limits::kCoordinateMm);
        if (!point) {
            return Error{point.error()};
        }
        const auto hit = snapToSurface(bone, *point, "--fragment-at");
        if (!hit) {
            return Error{hit.error()};
        }
        return std::optional<std::size_t>(std::size_t(fragmentOfTriangle(fragments, hit->triangle)));
    }
    return std::optional<std::size_t>();
}

nlohmann::json rowsJson(const RigidMotion& motion)
{
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : rowsOf(motion)) {
        rows.push_back(nlohmann::json::array({row[0], row[1], row[2], row[3]}));
    }
    return rows;
}

nlohmann::json reportJson(const std::vector<Fragment>& fragments, std::optional<std::size_t> selected,
                          const RigidMotion& motion, const std::optional<MirrorAlignment>& alignment,
                          const std::optional<PlaneResult>& plane, const Timings& timings)
{
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < fragments.size(); ++i) {
        const bool chosen = selected == i;
        const RigidMotion own = chosen ? motion : RigidMotion{};
        const glm::dvec3 centre = fragments[i].centre;
        list.push_back(
            {{"index", i + 1},
             {"triangles", fragments[i].triangles.size()},
             {"selected", chosen},
             {"transform", rowsJson(own)},
             {"rmse_mm", chosen && alignment ? nlohmann::json(alignment->rmsMm) : nlohmann::json()},
             {"motion_mm", shiftOf(own, centre)},
             {"motion_deg", rotationDegrees(own)}});
    }
    nlohmann::json document = {{"fragments", list},
                               {"timings_ms",
                                {{"load", timings.load},
                                 {"fragments", timings.fragments},
                                 {"mirror_plane", timings.mirrorPlane},
                                 {"align", timings.align},
                                 {"write", timings.write}}}};
    if (plane) {
        document["mirror_plane"] = {
            {"point", pointJson(plane->plane.point)},
            {"normal", pointJson(plane->plane.normal)},
            {"rms_mm", plane->rmsMm ? nlohmann::json(*plane->rmsMm) : nlohmann::json()}};
    }
    return document;
}

} // namespace

int runReduce(std::span<const std::string> words, CliStreams& io)
{
    const auto arguments = Arguments::parse(words, withSurfaceOptions({{"fragment", true},
                                                                       {"fragment-at", true},
                                                                       {"move", true},
                                                                       {"align-mirror", false},
                                                                       {"mirror-plane", true},
                                                                       {"out", true},
                                                                       {"ascii", false},
                                                                       {"json", true},
                                                                       {"save-plan", true},
                                                                       kSplitOption}));
    if (!arguments) {
        return usageError(io, kName, arguments.error());
    }
    const auto source = surfaceSourceFrom(*arguments);
    if (!source) {
        return usageError(io, kName, source.error());
    }
    const std::string* out = arguments->value("out");
    const std::string* json = arguments->value("json");
    const std::string* planPath = arguments->value("save-plan");
    if (!out && !json && !planPath) {
        return usageError(io, kName, "--out, --json or --save-plan is required");
    }
    if (arguments->value("fragment") && arguments->value("fragment-at")) {
        return usageError(io, kName, "--fragment and --fragment-at both name the fragment: give one");
    }
    const bool moves = arguments->value("move") || arguments->flag("align-mirror");
    if (moves && !arguments->value("fragment") && !arguments->value("fragment-at")) {
        return usageError(io, kName, "which fragment moves? give --fragment K or --fragment-at X,Y,Z");
    }
    std::optional<Arguments::TwoTriples> move;
    if (arguments->value("move")) {
        auto parsed = arguments->twoTriples("move", "RX,RY,RZ,TX,TY,TZ", {"turn", limits::kFragmentTurnDeg},
                                            {"shift", limits::kCoordinateMm});
        if (!parsed) {
            return usageError(io, kName, parsed.error());
        }
        move = *parsed;
    }
    const auto givenPlane = givenMirrorPlane(*arguments);
    if (!givenPlane) {
        return usageError(io, kName, givenPlane.error());
    }
    const auto splitLine = splitLineOption(*arguments);
    if (!splitLine) {
        return usageError(io, kName, splitLine.error());
    }

    Timings timings;
    // With the report on standard output, what is said goes to standard error.
    std::ostream& says = json && *json == "-" ? io.err : io.out;
    Stopwatch clock;
    const SplitBone split = loadSplitBone(*source, *splitLine, io.err, io.progress);
    if (!split.bone) {
        return commandError(io, kName, split.exitCode, split.problem);
    }
    const Bone* bone = &*split.bone;
    timings.load = clock.elapsedMs();
    clock.restart();
    const std::vector<Fragment> fragments = findFragments(bone->mesh());
    timings.fragments = clock.elapsedMs();
    const auto selected = selectedFragment(*arguments, *bone->surface, fragments);
    if (!selected) {
        return usageError(io, kName, selected.error());
    }
    const auto plane = mirrorPlaneOf(*arguments, *givenPlane, *bone->surface, timings.mirrorPlane);
    if (!plane) {
        return commandError(io, kName, ExitPlacementFailed, plane.error());
    }
    if (*plane) {
        const MirrorPlane& p = (*plane)->plane;
        says << std::fixed << std::setprecision(3) << "mirror plane: through (" << p.point.x << ", "
             << p.point.y << ", " << p.point.z << ") normal (" << p.normal.x << ", " << p.normal.y << ", "
             << p.normal.z << ")";
        if ((*plane)->rmsMm) {
            says << ", the mirror image " << *(*plane)->rmsMm << " mm rms from the bone";
        }
        says << '\n';
    }

    RigidMotion motion;
    std::optional<MirrorAlignment> alignment;
    std::vector<FragmentPose> poses;
    if (*selected) {
        const Fragment& fragment = fragments[**selected];
        if (move) {
            motion = motionFromAngles(glm::dvec3(move->first), glm::dvec3(move->second), fragment.centre);
        }
        const auto pose = [&] {
            return FragmentPose{std::uint32_t(**selected + 1), std::uint32_t(fragment.triangles.size()),
                                motion, alignment ? std::optional(alignment->rmsMm) : std::nullopt};
        };
        if (arguments->flag("align-mirror")) {
            clock.restart();
            const FragmentPose moved = pose();
            const auto posed = posedMesh(bone->mesh(), fragments, std::span(&moved, 1));
            auto aligned = posed ? alignToMirror(*posed, fragments, **selected, (*plane)->plane)
                                 : Expected<MirrorAlignment>(Error{posed.error()});
            timings.align = clock.elapsedMs();
            if (!aligned) {
                return commandError(io, kName, ExitPlacementFailed, aligned.error());
            }
            alignment = *aligned;
            motion = then(motion, aligned->motion);
        }
        if (!motion.isIdentity()) {
            poses.push_back(pose());
        }
        const glm::dvec3 centre = fragment.centre;
        says << std::fixed << std::setprecision(2) << "fragment " << **selected + 1 << " ("
             << fragment.triangles.size() << " triangles): moved "
             << shiftOf(motion, centre) << " mm, turned " << rotationDegrees(motion)
             << " deg";
        if (alignment) {
            says << "; aligned to the mirror " << alignment->rmsMm << " mm rms (" << alignment->pairs
                 << " points, " << alignment->iterations << " rounds)";
        }
        says << '\n';
    }

    clock.restart();
    if (out) {
        const auto reduced = posedMesh(bone->mesh(), fragments, poses);
        const Status written =
            reduced
                ? writeStl(*out, *reduced, arguments->flag("ascii") ? StlFormat::Ascii : StlFormat::Binary)
                : Status(Error{reduced.error()});
        if (!written) {
            return commandError(io, kName, ExitBadInput, written.error());
        }
        says << "wrote " << *out << " (" << fragments.size()
             << (fragments.size() == 1 ? " fragment, " : " fragments, ") << bone->mesh().triangles.size()
             << " triangles)\n";
    }
    if (planPath) {
        Plan plan;
        recordBone(plan, *bone);
        if (*splitLine) {
            plan.fractures.push_back(**splitLine);
        }
        plan.fragments = poses;
        if (Status saved = savePlan(plan, *planPath); !saved) {
            return commandError(io, kName, ExitBadInput, saved.error());
        }
        says << "wrote " << *planPath << '\n';
    }
    timings.write = clock.elapsedMs();
    if (json) {
        if (Status written = writeJsonOutput(
                *json, reportJson(fragments, *selected, motion, alignment, *plane, timings), io);
            !written) {
            return commandError(io, kName, ExitBadInput, written.error());
        }
    }
    return ExitOk;
}

} // namespace platefit
