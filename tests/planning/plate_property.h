// The machinery of the plates' property test (issue 20): random outward-facing
// sites on a bone, a plate of each model in turn built there through the real
// pipeline, and what became of it, with the command line that rebuilds it.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "planning/pipeline/plate_pipeline.h"

namespace platefit::test {

// A bone the test places on: what `platefit place` is given to open it (so a
// person can rebuild any plate of the test) and its surface, loaded the way
// the command loads it.
struct PropertyBone {
    std::string name;
    std::string meshArguments; // "--mesh /path/skull_2.9.inr --iso 2.9"
    std::shared_ptr<const Surface> surface;
};

// A fixed-seed generator whose numbers are the same with every standard
// library: mt19937's sequence is specified by the standard, the distributions'
// results are not, so the floats are made here.
class Random {
public:
    explicit Random(std::uint32_t seed) : m_engine(seed) {}
    float uniform() { return float(m_engine() >> 8) * 0x1p-24f; } // [0, 1)

private:
    std::mt19937 m_engine;
};

struct Site {
    glm::vec3 centre{0.0f}; // on the bone, where the plate's centre is planned
    glm::vec3 normal{0.0f};
};

// Area-weighted random points of a bone, kept when they face out: a ray from
// just above the point along its normal meets no bone within `clearance` mm
// (room for a hand to put a plate there; corners, fossae and cracks stay in).
class SiteSampler {
public:
    explicit SiteSampler(const Surface& surface, float clearance = 15.0f);
    Site next(Random& random);

private:
    const Surface& m_surface;
    float m_clearance;
    std::vector<double> m_cumulativeArea;
};

enum class Outcome {
    Built,    // built, and it holds every invariant (the pipeline's and the test's own)
    Refused,  // not built, for a reason of the bone ("surface ends ...")
    Flagged,  // not built: the pipeline found it breaks an invariant (a builder's defect)
    Breaking, // built, yet it breaks an invariant the pipeline let through (a defect of both)
};

struct Placed {
    std::string bone;
    std::string id;
    Site site;
    float angleDeg = 0.0f;
    Outcome outcome = Outcome::Built;
    std::string message;  // the refusal, or which invariant broke and where
    std::string category; // the first invariant checkPlateInvariants names ("flagged" by the pipeline)
    // The first of the test's own checks that fails (ownChecks), and where:
    // beside the category, since the checker names only its first break.
    std::string ownCategory;
    std::string ownMessage;
    float maxGapMm = 0.0f;
    float excessMm = 0.0f; // the most it is out of the pitch's or the reach's bounds (0: within them)
};

// Builds one plate of `article` at the site (aimed `angleDeg` about its normal,
// as `platefit place --angle` aims it) and classifies it.
Placed placePlate(const PropertyBone& bone, const std::string& article, const Site& site, float angleDeg);

// The test's own checks of a built plate, beside checkPlateInvariants: one
// closed outward shell (checkShell), ring centres a pitch apart within
// [pitch - 0.75, pitch + 0.35] mm, and every vertex within half the plate's
// length + 3.5 mm of its middle. The first one broken: (category, where).
std::optional<std::pair<std::string, std::string>> ownChecks(const PlateSpec& plate, const Implant& implant);

// `platefit place --mesh ... --plate ... --center x,y,z --angle a`, with numbers
// that round-trip, so the command builds the same plate.
std::string placeCommand(const PropertyBone& bone, const Placed& placed);

struct Tally {
    int placed = 0, built = 0, refused = 0, flagged = 0, breaking = 0;
    std::map<std::string, int> refusals;  // by message with its numbers masked ("surface ends # mm ...")
    std::map<std::string, int> breaks;    // by category
    std::map<std::string, int> ownBreaks; // by ownCategory, of the broken ones
    std::optional<Placed> worst;          // the built plate with the largest gap
    std::vector<Placed> broken;           // every flagged and breaking one

    void add(const Placed& placed);
    int brokenCount() const { return flagged + breaking; }
};

// `count` placements on the bone from `seed`, the catalog's models in turn.
Tally placeAtRandom(const PropertyBone& bone, int count, std::uint32_t seed);

// The tally in a few lines: counts, the commonest refusals, the breaks by
// category, the worst plate and the broken ones as command lines, the grossest
// (farthest out of the pitch's or the reach's bounds) first; at most
// `brokenLines` of them (all: -1).
std::string report(const PropertyBone& bone, const Tally& tally, int brokenLines = -1);

} // namespace platefit::test
