// The verdict's rules on hand-made fits: each threshold of the catalog decides
// its measure, the worst finding is the verdict, and each reason says the
// measure and its limit.
#include <doctest/doctest.h>

#include <algorithm>

#include "planning/fit/detail/plate_verdict.h"

using namespace platefit;

namespace {

// Four rings on bone with screws, three gentle bridges, small gaps: a plate that fits.
Fit goodFit()
{
    Fit fit;
    fit.maxGapMm = 0.4f;
    fit.rings.assign(4, RingFit{true, 0.0f, 6.0f, 5.0f});
    fit.bridges.assign(3, BridgeFit{5.0f, 0.0f, 0.0f});
    return fit;
}

Fit judged(Fit fit, const FitThresholds& thresholds = {})
{
    applyVerdict(fit, thresholds);
    return fit;
}

} // namespace

TEST_CASE("a plate within every limit fits, with no reasons")
{
    const Fit fit = judged(goodFit());
    CHECK(fit.verdict == Verdict::Fits);
    CHECK(fit.reasons.empty());
    CHECK(std::string(verdictName(Verdict::DoesNotFit)) == "does not fit");
}

TEST_CASE("each measure against its threshold, worst first")
{
    Fit bent = goodFit();
    bent.bridges[1].bendDeg = 23.0f;
    CHECK(judged(bent).verdict == Verdict::Check);
    CHECK(judged(bent).reasons == std::vector<std::string>{"bridge 2 bends 23°, over 15°"});
    // The surgeon's catalog may allow more.
    FitThresholds lenient;
    lenient.fitsMaxBendDeg = 25.0f;
    CHECK(judged(bent, lenient).verdict == Verdict::Fits);

    Fit justOver = goodFit();
    justOver.bridges[0].bendDeg = 15.04f;
    CHECK(judged(justOver).reasons == std::vector<std::string>{"bridge 1 bends 15.04°, over 15°"});

    Fit folded = goodFit();
    folded.bridges[2].bendDeg = 90.0f;
    folded.bridges[0].bendDeg = 20.0f;
    const Fit foldedJudged = judged(folded);
    CHECK(foldedJudged.verdict == Verdict::DoesNotFit);
    CHECK(foldedJudged.reasons ==
          std::vector<std::string>{"bridge 3 bends 90°, over 45°", "bridge 1 bends 20°, over 15°"});

    Fit apart = goodFit();
    apart.maxGapMm = 2.04f;
    CHECK(judged(apart).verdict == Verdict::Check);
    CHECK(judged(apart).reasons == std::vector<std::string>{"the largest gap is 2.0 mm, over 1.5 mm"});

    Fit off = goodFit();
    off.rings[2] = RingFit{false, 0.0f, 0.0f, std::nullopt};
    CHECK(judged(off).verdict == Verdict::DoesNotFit);
    CHECK(judged(off).reasons == std::vector<std::string>{"hole 3 has no bone under it"});

    Fit thin = goodFit();
    thin.rings[0] = RingFit{true, 0.0f, 3.0f, std::nullopt};
    CHECK(judged(thin).verdict == Verdict::Check);
    CHECK(judged(thin).reasons == std::vector<std::string>{"hole 1: no screw fits in 3.0 mm of bone"});

    Fit inside = goodFit();
    inside.maxPenetrationMm = 0.1f;
    CHECK(judged(inside).verdict == Verdict::Check);
    CHECK(judged(inside).reasons ==
          std::vector<std::string>{"the plate is inside the bone by 0.10 mm, over 0.05 mm"});
    inside.maxPenetrationMm = 0.4f;
    CHECK(judged(inside).verdict == Verdict::DoesNotFit);
}

TEST_CASE("across a fracture line: screws in each fragment, and holes clear of the line")
{
    Fit across = goodFit();
    // Fracture 2 (index 1): holes 1-3 left of it, hole 4 right; hole 3's rim
    // 1.96 mm from it, which must not read as the 2 mm limit.
    across.fracture = FractureSides{1, 3, 1, {1, 1, 1, -1}, {9.0f, 3.0f, 1.96f, 2.5f}};
    const Fit judgedAcross = judged(across);
    CHECK(judgedAcross.verdict == Verdict::Check);
    CHECK(judgedAcross.reasons == std::vector<std::string>{"1 screw right of fracture 2, needs 2",
                                                           "hole 3 is 1.96 mm from fracture 2"});

    // A hole with no bone is neither counted nor measured, and is the worse finding.
    across.rings[3] = RingFit{false, 0.0f, 0.0f, std::nullopt};
    across.fracture = FractureSides{0, 3, 0, {1, 1, 1, 0}, {9.0f, 3.0f, 2.5f, -1.0f}};
    CHECK(judged(across).verdict == Verdict::DoesNotFit);
    CHECK(judged(across).reasons ==
          std::vector<std::string>{"hole 4 has no bone under it", "0 screws right of fracture 1, needs 2"});

    Fit through = goodFit();
    through.fracture = FractureSides{0, 2, 2, {1, 1, -1, -1}, {8.0f, -0.3f, 4.0f, 10.0f}};
    CHECK(judged(through).reasons == std::vector<std::string>{"fracture 1 runs through hole 2"});

    // The catalog's limits decide: one screw a side and no distance asked.
    FitThresholds lenient;
    lenient.minScrewsPerSide = 1;
    lenient.minHoleToFracture = 0.0f;
    Fit fine = goodFit();
    fine.fracture = FractureSides{0, 3, 1, {1, 1, 1, -1}, {9.0f, 3.0f, 0.2f, 2.5f}};
    CHECK(judged(fine, lenient).verdict == Verdict::Fits);
    CHECK(judged(fine).reasons.size() == 2);
}

TEST_CASE(
    "bars at their limit name the corner they cannot follow, only where the bone turns more than they bend")
{
    // Bars 2 and 3 bent as far as they may (18° each), the bone turning 40° and
    // 30° concave under them, hole 3 standing 2.6 mm off it: they cannot follow
    // a 110° corner (180° less the bone's 70°).
    Fit corner = goodFit();
    for (const std::size_t bar : {1u, 2u}) {
        corner.bridges[bar].bendDeg = 18.0f;
        corner.bridges[bar].atLimit = true;
    }
    corner.bridges[1].boneTurnDeg = 40.0f;
    corner.bridges[2].boneTurnDeg = 30.0f;
    corner.rings[2] = RingFit{false, 2.6f, 6.0f, 5.0f, true}; // over hole_max_gap_mm: not on bone
    corner.maxGapMm = 2.6f;
    const Fit cornerJudged = judged(corner);
    CHECK(std::count(cornerJudged.reasons.begin(), cornerJudged.reasons.end(),
                     "bars 2–3 cannot follow a 110° corner: 2.6 mm gap under hole 3") == 1);
    // A convex edge is named an edge.
    corner.bridges[1].boneTurnDeg = -40.0f;
    corner.bridges[2].boneTurnDeg = -30.0f;
    const Fit edgeJudged = judged(corner);
    CHECK(std::count(edgeJudged.reasons.begin(), edgeJudged.reasons.end(),
                     "bars 2–3 cannot follow a 110° edge: 2.6 mm gap under hole 3") == 1);
    // The same bars over bone that turns less than they bend (10° in all): the
    // bone's turn is not what holds the hole off, and no corner is named; the
    // hole's gap and the bends still are.
    corner.bridges[1].boneTurnDeg = 6.0f;
    corner.bridges[2].boneTurnDeg = 4.0f;
    const Fit gentleJudged = judged(corner);
    for (const std::string& reason : gentleJudged.reasons) {
        CAPTURE(reason);
        CHECK(reason.find("cannot follow") == std::string::npos);
    }
    CHECK(gentleJudged.verdict == Verdict::DoesNotFit); // hole 3 stands 2.6 mm off: over hole_max_gap_mm
}
