// The fit's verdict: a list of rules, each comparing one measure of the fit
// with the catalog's thresholds and saying how bad it is and why. The worst
// finding is the verdict; the sentences are its reasons. Screws on each side
// of a fracture line are one rule among them.
#pragma once

#include <string>
#include <vector>

#include "planning/fit/plate_fit.h"

namespace platefit {

struct FitFinding {
    Verdict level = Verdict::Check;
    std::string reason; // "bridge 2 bends 23°, over 15°"
};

// Every finding of every rule, worst first.
std::vector<FitFinding> judgeFit(const Fit& fit, const FitThresholds& thresholds);

// Sets fit.verdict and fit.reasons from judgeFit.
void applyVerdict(Fit& fit, const FitThresholds& thresholds);

} // namespace platefit
