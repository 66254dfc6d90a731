// The verdict's rules: each turns one measure of the fit and its thresholds
// into findings with a sentence a surgeon can read.
#include "planning/fit/detail/plate_verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "core/number_text.h"

namespace platefit {

namespace {

// "23°": as few decimals as tell the measure from its limit (one below 10), so
// a bend just over the limit does not read "15°, over 15°".
std::string apartFrom(float value, float limit, const char* unit)
{
    int decimals = value < 10.0f ? 1 : 0;
    while (decimals < 3 && fixedText(value, decimals) == fixedText(limit, decimals)) {
        ++decimals;
    }
    return fixedText(value, decimals) + unit;
}

// "an" before a number read aloud with a vowel first ("an 80° corner", "an 18°
// edge", "an 11° edge"), "a" otherwise.
std::string article(float value)
{
    const int whole = int(std::lround(value));
    const bool vowel = whole == 8 || whole == 11 || whole == 18 || (whole >= 80 && whole <= 89);
    return vowel ? "an " : "a ";
}

// "23°, over 15°".
std::string overLimit(float value, float limit, const char* unit)
{
    char limitText[32];
    std::snprintf(limitText, sizeof limitText, "%g%s", double(limit), unit);
    return apartFrom(value, limit, unit) + ", over " + limitText;
}

// How far a hole stands off the bone beyond what its compression bend means it to.
float misfit(const RingFit& hole) { return hole.gapMm - hole.intendedGapMm; }

using Rule = void (*)(const Fit&, const FitThresholds&, std::vector<FitFinding>&);

void gapRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    if (fit.maxGapMm > t.fitsMaxGap) {
        findings.push_back(
            {Verdict::Check, "the largest gap is " + overLimit(fit.maxGapMm, t.fitsMaxGap, " mm")});
    }
}

void bendRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    for (std::size_t i = 0; i < fit.bridges.size(); ++i) {
        const float bend = fit.bridges[i].bendDeg;
        const bool fails = bend > t.failBendDeg;
        if (fails || bend > t.fitsMaxBendDeg) {
            findings.push_back({fails ? Verdict::DoesNotFit : Verdict::Check,
                                "bridge " + std::to_string(i + 1) + " bends " +
                                    overLimit(bend, fails ? t.failBendDeg : t.fitsMaxBendDeg, "°")});
        }
    }
}

void holeRule(const Fit& fit, const FitThresholds&, std::vector<FitFinding>& findings)
{
    for (std::size_t i = 0; i < fit.rings.size(); ++i) {
        const RingFit& hole = fit.rings[i];
        const std::string name = "hole " + std::to_string(i + 1);
        if (!hole.onBone) {
            findings.push_back(
                {Verdict::DoesNotFit, hole.boneBelow
                                          ? name + " stands " + fixedText(hole.gapMm, 1) + " mm off the bone"
                                          : name + " has no bone under it"});
        } else if (!hole.screwMm) {
            findings.push_back({Verdict::Check, name + ": no screw fits in " +
                                                    fixedText(hole.boneThicknessMm, 1) + " mm of bone"});
        }
    }
}

// Where bars are bent as far as the plate allows and a hole among their rings
// still stands off the bone: the bone turns more than the plate can there.
void followRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    for (std::size_t first = 0; first < fit.bridges.size();) {
        if (!fit.bridges[first].atLimit) {
            ++first;
            continue;
        }
        std::size_t last = first;
        float turn = fit.bridges[first].boneTurnDeg, bent = fit.bridges[first].bendDeg;
        while (last + 1 < fit.bridges.size() && fit.bridges[last + 1].atLimit) {
            turn += fit.bridges[++last].boneTurnDeg;
            bent += fit.bridges[last].bendDeg;
        }
        if (std::abs(turn) <= bent) {
            first = last + 1; // the bone turns no more than the bars do: not what holds them off
            continue;
        }
        // The hole of the run's rings that stands farthest off the bone under it.
        std::optional<std::size_t> worst;
        for (std::size_t h = first; h <= last + 1 && h < fit.rings.size(); ++h) {
            if (fit.rings[h].boneBelow && (!worst || misfit(fit.rings[h]) > misfit(fit.rings[*worst]))) {
                worst = h;
            }
        }
        if (worst && misfit(fit.rings[*worst]) > t.fitsMaxGap) {
            const float gap = misfit(fit.rings[*worst]);
            const float angle = 180.0f - std::min(180.0f, std::abs(turn));
            const std::string bars =
                first == last ? "bar " + std::to_string(first + 1)
                              : "bars " + std::to_string(first + 1) + "–" + std::to_string(last + 1);
            findings.push_back({gap > t.holeMaxGap ? Verdict::DoesNotFit : Verdict::Check,
                                bars + " cannot follow " + article(angle) + fixedText(angle, 0) + "°" +
                                    (turn > 0.0f ? " corner" : " edge") + ": " + fixedText(gap, 1) + " mm" +
                                    " gap under hole " + std::to_string(*worst + 1)});
        }
        first = last + 1;
    }
}

void penetrationRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    const bool fails = fit.maxPenetrationMm > t.failPenetration;
    if (fails || fit.maxPenetrationMm > t.fitsMaxPenetration) {
        findings.push_back(
            {fails ? Verdict::DoesNotFit : Verdict::Check,
             "the plate is inside the bone by " +
                 overLimit(fit.maxPenetrationMm, fails ? t.failPenetration : t.fitsMaxPenetration, " mm")});
    }
}

// "1 screw left of fracture 1, needs 2": fewer screws where the plate holds bone than the catalog asks for.
FitFinding tooFewScrews(int count, const std::string& where, const FitThresholds& t)
{
    return {Verdict::Check, std::to_string(count) + (count == 1 ? " screw " : " screws ") + where + ", needs " +
                                std::to_string(t.minScrewsPerSide)};
}

// Screws in each fragment, and holes kept clear of the line.
void fractureRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    if (!fit.fracture) {
        return;
    }
    const FractureSides& sides = *fit.fracture;
    const std::string fracture = "fracture " + std::to_string(sides.line + 1);
    for (const auto& [count, side] : {std::pair{sides.left, "left"}, std::pair{sides.right, "right"}}) {
        if (count < t.minScrewsPerSide) {
            findings.push_back(tooFewScrews(count, std::string(side) + " of " + fracture, t));
        }
    }
    for (std::size_t i = 0; i < sides.side.size() && i < sides.clearanceMm.size(); ++i) {
        const float clearance = sides.clearanceMm[i];
        if (sides.side[i] == 0 || !(clearance < t.minHoleToFracture)) {
            continue;
        }
        const std::string hole = "hole " + std::to_string(i + 1);
        findings.push_back(
            {Verdict::Check,
             clearance <= 0.0f
                 ? fracture + " runs through " + hole
                 : hole + " is " + apartFrom(clearance, t.minHoleToFracture, " mm") + " from " + fracture});
    }
}

// A plate that joins fragments holds each of them by enough screws.
void fragmentRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    if (!fit.fragments || fit.fragments->screws.size() < 2) {
        return;
    }
    for (const auto& [fragment, count] : fit.fragments->screws) {
        if (count < t.minScrewsPerSide) {
            findings.push_back(tooFewScrews(count, "in fragment " + std::to_string(fragment), t));
        }
    }
}

} // namespace

std::vector<FitFinding> judgeFit(const Fit& fit, const FitThresholds& thresholds)
{
    const Rule rules[] = {bendRule, holeRule, followRule, penetrationRule, gapRule, fractureRule, fragmentRule};
    std::vector<FitFinding> findings;
    for (const Rule& rule : rules) {
        rule(fit, thresholds, findings);
    }
    std::stable_sort(findings.begin(), findings.end(),
                     [](const FitFinding& a, const FitFinding& b) { return a.level > b.level; });
    return findings;
}

void applyVerdict(Fit& fit, const FitThresholds& thresholds)
{
    fit.verdict = Verdict::Fits;
    fit.reasons.clear();
    for (const FitFinding& finding : judgeFit(fit, thresholds)) {
        fit.verdict = std::max(fit.verdict, finding.level);
        fit.reasons.push_back(finding.reason);
    }
}

} // namespace platefit
