// Random placements and their classification (see plate_property.h).
#include "planning/plate_property.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <regex>
#include <sstream>

#include "mesh/mesh_topology.h"
#include "planning/plate/plate_invariants.h"
#include "planning/plate_checks.h"

namespace platefit::test {

namespace {

// The pipeline refused the plate for breaking an invariant (it says which).
bool flaggedByPipeline(const PlateGeometry& geometry) { return geometry.defect.has_value(); }

std::string number(float value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(value));
    return text;
}

std::string fixed(float value, int decimals = 1)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, double(value));
    return text;
}

// Messages that differ only in their numbers are one kind of refusal.
std::string masked(const std::string& message)
{
    static const std::regex numbers("-?[0-9]+(\\.[0-9]+)?");
    return std::regex_replace(message, numbers, "#");
}

// How far the plate is out of the pitch's and the reach's bounds at its worst
// (0 within them): a measure of how gross a break is.
float excess(const PlateSpec& plate, const Implant& implant)
{
    float worst = 0.0f;
    for (std::size_t i = 0; i < plate.pitches.size() && i + 1 < implant.rings.size(); ++i) {
        const float apart = glm::distance(implant.rings[i].centre, implant.rings[i + 1].centre);
        worst = std::max(
            {worst, plate.pitches[i] - kPitchShorterBy - apart, apart - plate.pitches[i] - kPitchLongerBy});
    }
    const float reach = 0.5f * plate.overallLength() + kReachBeyondHalfLength;
    for (const glm::vec3& p : implant.shell.positions) {
        worst = std::max(worst, glm::distance(p, implant.middle) - reach);
    }
    return worst;
}

const char* outcomeName(Outcome outcome)
{
    switch (outcome) {
    case Outcome::Built: return "built";
    case Outcome::Refused: return "refused";
    case Outcome::Flagged: return "flagged";
    case Outcome::Breaking: return "breaking";
    }
    return "?";
}

} // namespace

SiteSampler::SiteSampler(const Surface& surface, float clearance) : m_surface(surface), m_clearance(clearance)
{
    const TriMesh& mesh = surface.mesh();
    double sum = 0.0;
    m_cumulativeArea.reserve(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        sum += 0.5 * double(glm::length(triangleAreaNormal(mesh, t)));
        m_cumulativeArea.push_back(sum);
    }
}

Site SiteSampler::next(Random& random)
{
    const TriMesh& mesh = m_surface.mesh();
    for (int attempt = 0; attempt < 100000; ++attempt) {
        const double at = double(random.uniform()) * m_cumulativeArea.back();
        const std::size_t t =
            std::size_t(std::upper_bound(m_cumulativeArea.begin(), m_cumulativeArea.end(), at) -
                        m_cumulativeArea.begin());
        const glm::uvec3 corners = mesh.triangles[std::min(t, mesh.triangles.size() - 1)];
        // Uniform over the triangle.
        const float r1 = std::sqrt(random.uniform()), r2 = random.uniform();
        const glm::vec3 point = (1.0f - r1) * mesh.positions[corners.x] +
                                r1 * (1.0f - r2) * mesh.positions[corners.y] +
                                r1 * r2 * mesh.positions[corners.z];
        // Where `platefit place --center` puts it, and the normal it aims by.
        const auto placed = placeOnSurface(m_surface, point, {1.0f, 0.0f, 0.0f});
        if (!placed) {
            continue;
        }
        const glm::vec3 above = placed->centre + 0.05f * placed->normal;
        if (!m_surface.pick({above, placed->normal, 0.0f, m_clearance})) {
            return {placed->centre, placed->normal};
        }
    }
    FAIL("no outward-facing site found in 100000 tries");
    return {};
}

std::optional<std::pair<std::string, std::string>> ownChecks(const PlateSpec& plate, const Implant& implant)
{
    const ShellCheck shell = checkShell(implant.shell);
    if (!shell.closedOutward()) {
        std::ostringstream where;
        where << shell.boundaryEdges << " boundary, " << shell.nonManifoldEdges << " non-manifold, "
              << shell.misorientedEdges << " misoriented edges, volume " << shell.volume << " mm3";
        return std::pair{std::string("closed shell (test)"), where.str()};
    }
    if (implant.rings.size() != plate.pitches.size() + 1) {
        return std::pair{std::string("pitch (test)"), std::to_string(implant.rings.size()) + " rings for " +
                                                          std::to_string(plate.holes()) + " holes"};
    }
    for (std::size_t i = 0; i < plate.pitches.size(); ++i) {
        const float apart = glm::distance(implant.rings[i].centre, implant.rings[i + 1].centre);
        const float pitch = plate.pitches[i];
        if (apart < pitch - kPitchShorterBy || apart > pitch + kPitchLongerBy) {
            return std::pair{
                std::string(apart < pitch ? "pitch: rings close (test)" : "pitch: rings apart (test)"),
                "rings " + std::to_string(i + 1) + " and " + std::to_string(i + 2) + " are " +
                    fixed(apart, 2) + " mm apart, the pitch is " + fixed(pitch, 1) + " mm"};
        }
    }
    const float reach = 0.5f * plate.overallLength() + kReachBeyondHalfLength;
    float farthest = 0.0f;
    for (const glm::vec3& p : implant.shell.positions) {
        farthest = std::max(farthest, glm::distance(p, implant.middle));
    }
    if (farthest > reach) {
        return std::pair{std::string("reach (test)"),
                         "a vertex " + fixed(farthest) + " mm from the middle, " + fixed(reach) + " allowed"};
    }
    return std::nullopt;
}

Placed placePlate(const PropertyBone& bone, const std::string& article, const Site& site, float angleDeg)
{
    Placed placed;
    placed.bone = bone.name;
    placed.id = article;
    placed.site = site;
    placed.angleDeg = angleDeg;
    const Catalog& catalog = builtinCatalog();
    PlannedPlate planned;
    planned.id = article;
    planned.centre = site.centre;
    planned.direction = directionFromAngle(site.normal, angleDeg);
    planned.kept = true;
    const PlateGeometry geometry = computePlate(*bone.surface, catalog, planned, PlateRequest{true, false});
    if (flaggedByPipeline(geometry)) {
        placed.outcome = Outcome::Flagged;
        placed.message = geometry.problem;
        placed.category = "flagged";
        return placed;
    }
    if (!geometry.problem.empty() || !geometry.implant) {
        placed.outcome = Outcome::Refused;
        placed.message = geometry.problem.empty() ? "no implant and no problem" : geometry.problem;
        return placed;
    }
    placed.maxGapMm = geometry.fit ? geometry.fit->maxGapMm : 0.0f;
    const PlateSpec& plate = *catalog.find(article);
    placed.excessMm = excess(plate, *geometry.implant);
    if (const auto own = ownChecks(plate, *geometry.implant)) {
        placed.outcome = Outcome::Breaking;
        placed.ownCategory = own->first;
        placed.ownMessage = own->second;
    }
    if (const auto broken = checkPlateInvariants(plate, *geometry.implant, &builtinCatalog().rings())) {
        placed.outcome = Outcome::Breaking;
        placed.category = invariantName(broken->invariant);
        placed.message = broken->message;
    } else if (placed.outcome == Outcome::Breaking) {
        placed.category = "passes checkPlateInvariants";
    }
    return placed;
}

std::string placeCommand(const PropertyBone& bone, const Placed& placed)
{
    return "platefit place " + bone.meshArguments + " --plate " + placed.id + " --center " +
           number(placed.site.centre.x) + "," + number(placed.site.centre.y) + "," +
           number(placed.site.centre.z) + " --angle " + number(placed.angleDeg);
}

void Tally::add(const Placed& placed)
{
    ++this->placed;
    switch (placed.outcome) {
    case Outcome::Built:
        ++built;
        if (!worst || placed.maxGapMm > worst->maxGapMm) {
            worst = placed;
        }
        return;
    case Outcome::Refused:
        ++refused;
        ++refusals[masked(placed.message)];
        return;
    case Outcome::Flagged: ++flagged; break;
    case Outcome::Breaking: ++breaking; break;
    }
    ++breaks[placed.category];
    if (!placed.ownCategory.empty()) {
        ++ownBreaks[placed.ownCategory];
    }
    broken.push_back(placed);
}

Tally placeAtRandom(const PropertyBone& bone, int count, std::uint32_t seed)
{
    Random random(seed);
    SiteSampler sampler(*bone.surface);
    // Straight plates only: a shaped plate is laid arm by arm (issue 22), which its builder's tests cover.
    std::vector<PlateSpec> plates;
    std::copy_if(builtinCatalog().plates().begin(), builtinCatalog().plates().end(),
                 std::back_inserter(plates), [](const PlateSpec& plate) { return plate.straight(); });
    Tally tally;
    for (int k = 0; k < count; ++k) {
        const Site site = sampler.next(random);
        const float angle = 360.0f * random.uniform();
        tally.add(placePlate(bone, plates[std::size_t(k) % plates.size()].id, site, angle));
    }
    return tally;
}

std::string report(const PropertyBone& bone, const Tally& tally, int brokenLines)
{
    std::ostringstream out;
    const auto percent = [&](int n) {
        return fixed(100.0f * float(n) / float(std::max(1, tally.placed))) + "%";
    };
    out << bone.name << ": " << tally.placed << " placed, " << tally.built << " built ("
        << percent(tally.built) << "), " << tally.refused << " refused (" << percent(tally.refused) << "), "
        << tally.brokenCount() << " broken (" << tally.flagged << " flagged by the pipeline, "
        << tally.breaking << " built although they break an invariant)\n";
    std::vector<std::pair<int, std::string>> refusals;
    for (const auto& [message, n] : tally.refusals) {
        refusals.emplace_back(n, message);
    }
    std::sort(refusals.begin(), refusals.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; k < std::min<std::size_t>(refusals.size(), 4); ++k) {
        out << "  refused " << refusals[k].first << "x: " << refusals[k].second << '\n';
    }
    for (const auto& [category, n] : tally.breaks) {
        out << "  broken " << n << "x, the checker's first break: " << category << '\n';
    }
    for (const auto& [category, n] : tally.ownBreaks) {
        out << "  broken " << n << "x, the test's own checks: " << category << '\n';
    }
    if (tally.worst) {
        out << "  worst built (largest gap " << fixed(tally.worst->maxGapMm, 2)
            << " mm): " << placeCommand(bone, *tally.worst) << '\n';
    }
    std::vector<Placed> broken = tally.broken;
    std::stable_sort(broken.begin(), broken.end(),
                     [](const Placed& a, const Placed& b) { return a.excessMm > b.excessMm; });
    const std::size_t shown =
        brokenLines < 0 ? broken.size() : std::min(broken.size(), std::size_t(brokenLines));
    for (std::size_t k = 0; k < shown; ++k) {
        const Placed& placed = broken[k];
        out << "  " << outcomeName(placed.outcome) << " [" << placed.category << "] " << placed.message;
        if (!placed.ownCategory.empty()) {
            out << "; [" << placed.ownCategory << "] " << placed.ownMessage << " (pitch or reach out by "
                << fixed(placed.excessMm, 1) << " mm at worst)";
        }
        out << ": " << placeCommand(bone, placed) << '\n';
    }
    if (shown < broken.size()) {
        out << "  ... and " << broken.size() - shown << " more broken\n";
    }
    return out.str();
}

} // namespace platefit::test
