// Laying a shaped plate: the root's place (walked to from the centre when the
// layout has no vertex there), then each run from the ring it leaves, again
// with the rings that could not clear the bone aimed higher, then the shell
// stitched from the layout's elements and the runs' bars.
#include "planning/plate/shaped_implant.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "planning/plate/chain_on_bone.h"
#include "planning/plate/detail/arm_aim.h"
#include "planning/plate/detail/bone_clearance.h"
#include "planning/plate/detail/layout_runs.h"
#include "planning/plate/detail/shell_parts.h"
#include "planning/plate/plate_centreline.h"
#include "planning/plate/plate_path.h"

namespace platefit {

namespace {

// The runs are laid again at most this often, each time with the rings whose
// runs could not clear the bone from them raised by what they needed.
constexpr int kRiseRounds = 4;
constexpr float kRiseTolerance = 1e-3f; // mm
// A run's path reaches this far past its end rings' rims, and behind its first.
constexpr float kPathMargin = 1.5f; // mm

glm::vec3 turned(const glm::vec3& v, const glm::vec3& axis, float angle)
{
    return glm::angleAxis(angle, axis) * v;
}

const ArmMarker* markerAt(const std::vector<ArmMarker>& markers, int hole)
{
    const auto found =
        std::find_if(markers.begin(), markers.end(), [hole](const ArmMarker& m) { return m.hole == hole; });
    return found == markers.end() ? nullptr : &*found;
}

std::string holeList(const std::vector<int>& holes)
{
    std::string text;
    for (std::size_t k = 0; k < holes.size(); ++k) {
        text += (k == 0 ? "" : k + 1 == holes.size() ? " and " : ", ") + std::to_string(holes[k] + 1);
    }
    return text;
}

// Where a vertex of the layout was laid.
struct VertexPose {
    glm::vec3 centre{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 xAxis{1.0f, 0.0f, 0.0f}; // the layout's +x there, in the ring's plane
    glm::vec3 along{1.0f, 0.0f, 0.0f}; // the direction of the run that laid it
    int arm = 0;                       // that run
    float sigma = 0.0f;                // along its centreline
    float lift = 0.0f;                 // off its centreline
};

struct LaidPlate {
    std::vector<VertexPose> poses;
    std::vector<ImplantArm> arms;    // one per run
    std::vector<ChainOnBone> chains; // one per run
    std::vector<float> rise;         // per vertex: how far its runs need it higher
};

// The root's place: the centre itself, or the point the layout puts the root
// at, walked to over the bone from the centre; with the layout's +x there.
Expected<VertexPose> rootPose(const PlateSpec& plate, const Surface& surface, const ShapedRequest& request,
                              const glm::vec2& root)
{
    const Placement& at = request.placement;
    const float reach = glm::length(root);
    if (reach < 1e-3f) {
        return VertexPose{at.centre, at.normal, at.direction, at.direction};
    }
    const float heading = std::atan2(root.y, root.x);
    BaselineRequest walk;
    walk.placement = {at.centre, at.normal, turned(at.direction, at.normal, heading)};
    walk.halfLength = 0.5f * reach + kPathMargin;
    walk.shift = 0.5f * reach;
    walk.accuracy = request.accuracy;
    walk.maxSpan = request.maxSpan;
    const Baseline path = computeBaseline(surface, walk);
    const std::vector<BaselineSample>& trace = path.trace.size() >= 2 ? path.trace : path.samples;
    if (!path.complete() || trace.size() < 2) {
        return fail("cannot build " + plate.id + ": its root hole is " + path.problem);
    }
    std::size_t k = 1;
    while (k + 1 < trace.size() && trace[k].s < reach) {
        ++k;
    }
    const BaselineSample &a = trace[k - 1], &b = trace[k];
    const float w = b.s > a.s ? std::clamp((reach - a.s) / (b.s - a.s), 0.0f, 1.0f) : 1.0f;
    const glm::vec3 normal = glm::normalize(glm::mix(a.n, b.n, w));
    const glm::vec3 tangent = glm::normalize(b.p - a.p - glm::dot(b.p - a.p, normal) * normal);
    const glm::vec3 xAxis = turned(tangent, normal, -heading);
    return VertexPose{glm::mix(a.p, b.p, w), normal, xAxis, xAxis};
}

// How far the root ring, flat at its place, dips into the bone under its
// footprint (on a concave spot its rim does): it stands that much higher.
float footprintDip(const PlateSpec& plate, const Surface& surface, const VertexPose& root)
{
    ChainOnBone alone;
    alone.rings.push_back({root.centre, root.normal, root.xAxis, 0.0f, 0.0f});
    float deepest = 0.0f;
    for (const Dip& dip : dipsIntoBone(surface, plate, alone, kRiseTolerance)) {
        deepest = dip.beyondLook ? deepest : std::max(deepest, dip.depth + kRiseTolerance);
    }
    return deepest;
}

// A run traced from the ring it leaves and laid on the bone.
struct LaidRun {
    Baseline path;
    ChainOnBone chain;
};

// Traces the run's path from `foot` (through `through`, a point on the bone,
// when its end is dragged) and lays its chain from `held`.
Expected<LaidRun> layRun(const PlateSpec& plate, const LayoutRun& run, const Surface& surface,
                         const ShapedRequest& request, const Placement& foot, const RingOnBone& held,
                         const std::vector<float>& aim, const std::optional<glm::vec3>& through)
{
    const float R = 0.5f * plate.ringOuterDiameter;
    float length = 0.0f;
    for (const float pitch : run.pitches) {
        length += pitch;
    }
    BaselineRequest pathRequest;
    pathRequest.placement = foot;
    pathRequest.halfLength = 0.5f * length + R + kPathMargin;
    pathRequest.shift = 0.5f * length;
    pathRequest.accuracy = request.accuracy;
    pathRequest.maxSpan = request.maxSpan;
    pathRequest.closingRadius = plate.system.minBendRadius;
    pathRequest.closingHalfWidth = R;
    if (through) {
        pathRequest.markers.push_back({length, *through}); // the walk heads for it from the start
    }
    Baseline path = computeBaseline(surface, pathRequest);
    if (!path.complete()) {
        return fail("cannot build " + plate.id + ": toward hole " + std::to_string(run.vertices.back() + 1) +
                    " " + path.problem);
    }
    RunRequest runRequest{run.pitches, {}, {}};
    for (const int vertex : run.vertices) {
        runRequest.aimAbove.push_back(aim[std::size_t(vertex)]);
    }
    ChainOnBone chain = layRunOnBone(plate, runRequest, path.centreline, 0.0f, held, &surface);
    return LaidRun{std::move(path), std::move(chain)};
}

// Lays every run once, the vertices aimed `aim` above the bone (the root
// lifted by its aim), and says how far each run's first ring would have to
// rise for it to clear the bone. A run whose end is dragged is aimed so that
// its end ring lands on the marker, as far as its bars can turn.
Expected<LaidPlate> layRuns(const PlateSpec& plate, const PlateLayout& layout, const LayoutPlan& plan,
                            const Surface& surface, const ShapedRequest& request, VertexPose root,
                            const std::vector<float>& aim)
{
    LaidPlate laid;
    laid.poses.resize(std::size_t(layout.vertices()));
    laid.rise.assign(laid.poses.size(), 0.0f);
    root.centre += aim[std::size_t(plan.root)] * root.normal;
    root.lift = aim[std::size_t(plan.root)];
    if (!plan.runs.empty()) {
        root.along = turned(root.xAxis, root.normal, plan.runs.front().angle);
    }
    laid.poses[std::size_t(plan.root)] = root;
    for (std::size_t r = 0; r < plan.runs.size(); ++r) {
        const LayoutRun& run = plan.runs[r];
        const int start = run.vertices.front();
        const VertexPose& from = laid.poses[std::size_t(start)];
        const glm::vec3 direction = turned(from.xAxis, from.normal, run.angle);
        // The bone under it: below a ring raised to clear the bone, or over a gap.
        const Expected<Placement> foot =
            placeOnSurface(surface, from.centre - from.lift * from.normal, direction,
                           std::max(kDefaultGapReachMm, 0.5f * request.maxSpan));
        if (!foot) {
            return fail("cannot build " + plate.id + ": " + foot.error());
        }
        const RingOnBone held{from.centre, from.normal, direction, 0.0f, from.lift};
        const auto lay = [&](const std::optional<glm::vec3>& through) {
            return layRun(plate, run, surface, request, *foot, held, aim, through);
        };
        Expected<LaidRun> laidRun = fail("");
        if (const ArmMarker* marker = markerAt(request.armMarkers, run.vertices.back())) {
            laidRun = aimArm(marker->position, from.centre, from.normal, [&](const glm::vec3& through) {
                Expected<LaidRun> tried = lay(through);
                const std::optional<glm::vec3> end =
                    tried ? std::optional(tried->chain.rings.back().centre) : std::nullopt;
                return std::pair{std::move(tried), end};
            });
        } else {
            laidRun = lay(std::nullopt);
        }
        if (!laidRun) {
            return fail(laidRun.error());
        }
        ChainOnBone& chain = laidRun->chain;
        laid.rise[std::size_t(start)] = std::max(laid.rise[std::size_t(start)], chain.riseNeeded);
        for (std::size_t k = 1; k < run.vertices.size(); ++k) {
            const RingOnBone& ring = chain.rings[k];
            laid.poses[std::size_t(run.vertices[k])] = {
                ring.centre,    ring.normal, turned(ring.direction, ring.normal, -run.angle),
                ring.direction, int(r),      ring.sigma,
                ring.lift};
        }
        laid.arms.push_back({run.vertices, std::move(laidRun->path)});
        laid.chains.push_back(std::move(chain));
    }
    return laid;
}

// A ring's port as a bar's end: the middle of its section's bottom edge.
BarFrame portEnd(const TriMesh& shell, const Section& section, const VertexPose& pose, const glm::vec3& along,
                 float sigma)
{
    const glm::vec3 bottomMiddle = 0.5f * (shell.positions[section[0]] + shell.positions[section[1]]);
    return {bottomMiddle, pose.normal, along, sigma};
}

// The shell of the laid plate: each vertex's element at its pose, each bar
// from the port of the ring it leaves to that of the ring it reaches.
Expected<Implant> stitch(const PlateSpec& plate, const std::vector<RingElement>& elements,
                         const LayoutPlan& plan, LaidPlate laid)
{
    const PlateLayout& layout = plate.layout;
    const float R = 0.5f * plate.ringOuterDiameter;
    Implant implant;
    TriMesh& shell = implant.shell;
    std::vector<std::uint32_t> base(laid.poses.size());
    std::vector<glm::quat> rotation(laid.poses.size());
    for (std::size_t v = 0; v < laid.poses.size(); ++v) {
        const VertexPose& pose = laid.poses[v];
        const RingElement& element = elements[v];
        rotation[v] = ringRotation({pose.centre, pose.normal, pose.xAxis});
        base[v] = std::uint32_t(shell.positions.size());
        for (std::size_t i = 0; i < element.mesh.positions.size(); ++i) {
            const glm::vec3 p = pose.centre + rotation[v] * element.mesh.positions[i];
            shell.positions.push_back(p);
            if (std::abs(element.mesh.positions[i].y) < 1e-5f) {
                implant.underside.push_back({base[v] + std::uint32_t(i), -pose.normal,
                                             pose.sigma + glm::dot(p - pose.centre, pose.along), pose.arm});
            }
        }
        for (const glm::uvec3& t : element.mesh.triangles) {
            shell.triangles.push_back(t + glm::uvec3(base[v]));
        }
    }
    implant.bridges.resize(layout.bars.size());
    for (std::size_t r = 0; r < plan.runs.size(); ++r) {
        const LayoutRun& run = plan.runs[r];
        const ChainOnBone& chain = laid.chains[r];
        for (std::size_t k = 0; k + 1 < run.vertices.size(); ++k) {
            const int a = run.vertices[k], b = run.vertices[k + 1], bar = run.bars[k];
            const RingPort& portA = elements[std::size_t(a)].ports[std::size_t(portOfBar(layout, a, bar))];
            const RingPort& portB = elements[std::size_t(b)].ports[std::size_t(portOfBar(layout, b, bar))];
            const glm::vec3 outA = rotation[std::size_t(a)] * portA.direction;
            const glm::vec3 inB = -(rotation[std::size_t(b)] * portB.direction);
            const VertexPose &poseA = laid.poses[std::size_t(a)], &poseB = laid.poses[std::size_t(b)];
            Expected<Section> from = portSection(shell, portA, base[std::size_t(a)],
                                                 {poseA.centre, poseA.normal, outA}, plate.thickness);
            Expected<Section> to = portSection(shell, portB, base[std::size_t(b)],
                                               {poseB.centre, poseB.normal, inB}, plate.thickness);
            if (!from || !to) {
                return fail(!from ? from.error() : to.error());
            }
            const BarOnBone& laidBar = chain.bars[k];
            ImplantBridge& bridge = implant.bridges[std::size_t(bar)];
            bridge = {{portEnd(shell, *from, poseA, outA, chain.rings[k].sigma + R)},
                      laidBar.atLimit,
                      laidBar.boneTurnDeg,
                      a,
                      b};
            bridge.frames.insert(bridge.frames.end(), laidBar.frames.begin(), laidBar.frames.end());
            bridge.frames.push_back(portEnd(shell, *to, poseB, inB, chain.rings[k + 1].sigma - R));
            Section previous = *from;
            for (std::size_t f = 1; f + 1 < bridge.frames.size(); ++f) {
                const BarFrame& frame = bridge.frames[f];
                const Section section = addSection(shell, frame, 0.5f * plate.barWidth, plate.thickness);
                joinSections(shell, previous, section);
                for (const std::uint32_t bottom : {section[0], section[1]}) {
                    implant.underside.push_back({bottom, -frame.n, frame.sigma, int(r)});
                }
                previous = section;
            }
            joinSections(shell, previous, *to);
        }
    }
    for (std::size_t v = 0; v < laid.poses.size(); ++v) {
        const VertexPose& pose = laid.poses[v];
        const std::vector<CentrelinePoint>& centreline = laid.arms[std::size_t(pose.arm)].baseline.centreline;
        ImplantRing ring{pose.centre, pose.normal, pose.xAxis, -pose.normal, sOfSigma(centreline, pose.sigma),
                         pose.sigma,  pose.lift};
        (layout.isNode(int(v)) ? implant.nodes : implant.rings).push_back(ring);
    }
    implant.middle = laid.poses[std::size_t(plan.root)].centre;
    implant.centreline = laid.arms.front().baseline.centreline;
    implant.arms = std::move(laid.arms);
    computeVertexNormals(shell);
    return implant;
}

} // namespace

std::vector<int> armEndHoles(const PlateLayout& layout)
{
    std::vector<int> ends;
    for (const LayoutRun& run : planLayout(layout).runs) {
        const int end = run.vertices.back();
        const auto bars = std::count_if(layout.bars.begin(), layout.bars.end(),
                                        [end](const auto& bar) { return bar[0] == end || bar[1] == end; });
        if (!layout.isNode(end) && bars == 1) {
            ends.push_back(end);
        }
    }
    std::sort(ends.begin(), ends.end());
    return ends;
}

std::optional<std::string> armMarkerProblem(const PlateSpec& plate, const std::vector<ArmMarker>& markers)
{
    const std::vector<int> ends = armEndHoles(plate.layout);
    for (std::size_t k = 0; k < markers.size(); ++k) {
        const int hole = markers[k].hole;
        if (std::find(ends.begin(), ends.end(), hole) == ends.end()) {
            return "hole " + std::to_string(hole + 1) + " is not an arm end of " + plate.id +
                   (ends.empty() ? " (it has none)" : " (its arm ends are holes " + holeList(ends) + ")");
        }
        if (markerAt(markers, hole) != &markers[k]) {
            return "hole " + std::to_string(hole + 1) + " has two markers";
        }
    }
    return std::nullopt;
}

Expected<Implant> buildShapedImplant(const PlateSpec& plate, const std::vector<RingElement>& elements,
                                     const Surface& surface, const ShapedRequest& request)
{
    const PlateLayout& layout = plate.layout;
    if (elements.size() != std::size_t(layout.vertices()) || layout.bars.empty()) {
        return fail("cannot build " + plate.id + ": its layout has " + std::to_string(layout.vertices()) +
                    " vertices but " + std::to_string(elements.size()) + " ring elements");
    }
    if (const std::optional<std::string> problem = armMarkerProblem(plate, request.armMarkers)) {
        return fail("cannot build " + plate.id + ": " + *problem);
    }
    const LayoutPlan plan = planLayout(layout);
    const Expected<VertexPose> root = rootPose(plate, surface, request, layout.vertex(plan.root));
    if (!root) {
        return fail(root.error());
    }
    std::vector<float> aim(std::size_t(layout.vertices()), 0.0f);
    aim[std::size_t(plan.root)] = footprintDip(plate, surface, *root);
    Expected<LaidPlate> laid = fail("");
    for (int round = 0; round < kRiseRounds; ++round) {
        laid = layRuns(plate, layout, plan, surface, request, *root, aim);
        if (!laid) {
            return fail(laid.error());
        }
        const float most = *std::max_element(laid->rise.begin(), laid->rise.end());
        if (most <= kRiseTolerance || round + 1 == kRiseRounds) {
            break;
        }
        for (std::size_t v = 0; v < aim.size(); ++v) {
            aim[v] += laid->rise[v];
        }
    }
    return stitch(plate, elements, plan, std::move(*laid));
}

} // namespace platefit
