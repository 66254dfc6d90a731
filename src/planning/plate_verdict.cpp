// The verdict's rules: each turns one measure of the fit and its thresholds
// into findings with a sentence a surgeon can read.
#include "planning/plate_verdict.h"

#include <algorithm>
#include <cstdio>

namespace platefit {

namespace {

std::string number(float value, const char* unit)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.*f%s", value < 10.0f ? 1 : 0, double(value), unit);
    return text;
}

using Rule = void (*)(const Fit&, const FitThresholds&, std::vector<FitFinding>&);

void gapRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    if (fit.maxGapMm > t.fitsMaxGap) {
        findings.push_back({Verdict::Check, "the largest gap is " + number(fit.maxGapMm, " mm") + ", over " +
                                                number(t.fitsMaxGap, " mm")});
    }
}

void bendRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    for (std::size_t i = 0; i < fit.bridges.size(); ++i) {
        const float bend = fit.bridges[i].bendDeg;
        const bool fails = bend > t.failBendDeg;
        if (fails || bend > t.fitsMaxBendDeg) {
            findings.push_back({fails ? Verdict::DoesNotFit : Verdict::Check,
                                "bridge " + std::to_string(i + 1) + " bends " + number(bend, "°") +
                                    ", over " + number(fails ? t.failBendDeg : t.fitsMaxBendDeg, "°")});
        }
    }
}

void holeRule(const Fit& fit, const FitThresholds&, std::vector<FitFinding>& findings)
{
    for (std::size_t i = 0; i < fit.rings.size(); ++i) {
        const RingFit& hole = fit.rings[i];
        const std::string name = "hole " + std::to_string(i + 1);
        if (!hole.onBone) {
            findings.push_back({Verdict::DoesNotFit, name + " has no bone under it"});
        } else if (!hole.screwMm) {
            findings.push_back({Verdict::Check, name + ": no screw fits in " +
                                                    number(hole.boneThicknessMm, " mm") + " of bone"});
        }
    }
}

void penetrationRule(const Fit& fit, const FitThresholds& t, std::vector<FitFinding>& findings)
{
    const bool fails = fit.maxPenetrationMm > t.failPenetration;
    if (fails || fit.maxPenetrationMm > t.fitsMaxPenetration) {
        findings.push_back({fails ? Verdict::DoesNotFit : Verdict::Check,
                            "the plate is " + number(fit.maxPenetrationMm, " mm") +
                                " inside the bone, over " +
                                number(fails ? t.failPenetration : t.fitsMaxPenetration, " mm")});
    }
}

} // namespace

std::vector<FitFinding> judgeFit(const Fit& fit, const FitThresholds& thresholds)
{
    const Rule rules[] = {bendRule, holeRule, penetrationRule, gapRule};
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
