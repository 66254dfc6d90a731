// Building the plate report's JSON from a plate's geometry and fit.
#include "planning/pipeline/plate_report.h"

#include "mesh/mesh_topology.h"

namespace platefit {

namespace {

using nlohmann::json;

json vec3Json(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

json baselineJson(const Baseline& baseline)
{
    json samples = json::array();
    for (const BaselineSample& sample : baseline.samples) {
        samples.push_back({{"p", vec3Json(sample.p)}, {"n", vec3Json(sample.n)}, {"s", sample.s}});
    }
    return samples;
}

json spansJson(const std::vector<Span>& spans)
{
    json list = json::array();
    for (const Span& span : spans) {
        list.push_back({{"from_s", span.fromS}, {"to_s", span.toS}});
    }
    return list;
}

json ringsJson(const Implant& implant, const Fit* fit)
{
    json rings = json::array();
    for (std::size_t i = 0; i < implant.rings.size(); ++i) {
        const ImplantRing& ring = implant.rings[i];
        json entry = {{"center", vec3Json(ring.centre)},
                      {"normal", vec3Json(ring.normal)},
                      {"screw_axis", vec3Json(ring.screwAxis)},
                      {"s", ring.s}};
        if (fit && i < fit->rings.size()) {
            const RingFit& hole = fit->rings[i];
            entry["on_bone"] = hole.onBone;
            entry["gap_mm"] = hole.gapMm;
            entry["bone_thickness_mm"] = hole.boneThicknessMm;
            entry["screw_mm"] = hole.screwMm ? json(*hole.screwMm) : json(nullptr);
        }
        rings.push_back(std::move(entry));
    }
    return rings;
}

// Each bar with the layout vertices it joins, numbered from 1 (a shaped
// plate's nodes after its holes).
json bridgesJson(const Fit& fit, const Implant& implant)
{
    json bridges = json::array();
    for (std::size_t i = 0; i < fit.bridges.size(); ++i) {
        const BridgeFit& bridge = fit.bridges[i];
        json entry = {
            {"bend_deg", bridge.bendDeg}, {"inplane_deg", bridge.inplaneDeg}, {"twist_deg", bridge.twistDeg}};
        if (i < implant.bridges.size()) {
            entry["between"] = json::array({implant.bridges[i].from + 1, implant.bridges[i].to + 1});
        }
        bridges.push_back(std::move(entry));
    }
    return bridges;
}

// A straight plate's spans; a shaped plate's of each arm, with its number from 1.
json allSpansJson(const Fit& fit)
{
    json spans = spansJson(fit.spans);
    for (std::size_t arm = 0; arm < fit.armSpans.size(); ++arm) {
        for (json span : spansJson(fit.armSpans[arm])) {
            span["arm"] = arm + 1;
            spans.push_back(std::move(span));
        }
    }
    return spans;
}

json fitJson(const Fit& fit)
{
    json entry = {{"max_gap_mm", fit.maxGapMm},
                  {"mean_gap_mm", fit.meanGapMm},
                  {"max_penetration_mm", fit.maxPenetrationMm},
                  {"area_within_0_5mm", fit.areaWithin05},
                  {"area_within_1_5mm", fit.areaWithin15},
                  {"verdict", verdictName(fit.verdict)},
                  {"reasons", fit.reasons}};
    // Only a plate across a fracture line has sides: [left, right] (fracture.h).
    if (fit.fracture) {
        entry["holes_per_side"] = json::array({fit.fracture->left, fit.fracture->right});
    }
    // Only on a bone of several fragments: [{fragment, screws}], by fragment number.
    if (fit.fragments) {
        json screws = json::array();
        for (const auto& [fragment, count] : fit.fragments->screws) {
            screws.push_back({{"fragment", fragment}, {"screws", count}});
        }
        entry["screws_per_fragment"] = std::move(screws);
    }
    return entry;
}

} // namespace

nlohmann::json plateReport(const PlannedPlate& planned, const PlateGeometry& geometry)
{
    const Placement& placement = geometry.placement;
    const Fit* fit = geometry.fit ? &*geometry.fit : nullptr;
    json report = {
        {"article", planned.id},
        {"center", vec3Json(placement.centre)},
        {"normal", vec3Json(placement.normal)},
        {"direction", vec3Json(placement.direction)},
        {"angle_deg", angleOfDirection(placement.normal, placement.direction)},
        {"method", methodName(planned.method)},
        {"accuracy", planned.accuracy},
        {"shift_mm", geometry.shift},
        {"baseline", baselineJson(geometry.baseline)},
        {"rings", geometry.implant ? ringsJson(*geometry.implant, fit) : json::array()},
        {"bridges", fit && geometry.implant ? bridgesJson(*fit, *geometry.implant) : json::array()},
        {"spans", fit ? allSpansJson(*fit) : spansJson(geometry.baseline.spans)},
        {"fit", fit ? fitJson(*fit) : json(nullptr)},
        {"triangles", 0},
        {"closed", false},
        {"volume_mm3", 0.0},
        {"timings_ms",
         {{"snap", geometry.timings.snap},
          {"baseline", geometry.timings.baseline},
          {"implant", geometry.timings.implant},
          {"invariants", geometry.timings.invariants},
          {"fit", geometry.timings.fit}}},
    };
    if (geometry.implant) {
        const ShellCheck check = checkShell(geometry.implant->shell);
        report["triangles"] = geometry.implant->shell.triangles.size();
        report["closed"] = check.closedOutward();
        report["volume_mm3"] = check.volume;
    }
    if (!geometry.problem.empty()) {
        report["problem"] = geometry.problem;
    }
    if (geometry.defect) {
        report["defect"] = invariantName(*geometry.defect);
    }
    if (!geometry.warning.empty()) {
        report["warning"] = geometry.warning;
    }
    return report;
}

nlohmann::json platesReport(const std::vector<BuiltPlate>& plates)
{
    json list = json::array();
    for (const BuiltPlate& plate : plates) {
        list.push_back(plateReport(plate.planned, *plate.geometry));
    }
    return {{"plates", list}};
}

} // namespace platefit
