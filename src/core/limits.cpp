// Range checks of numbers against the limits of limits.h, with one wording.
#include "core/limits.h"

#include <cmath>
#include <cstdio>

namespace platefit::limits {

std::string numberText(double value)
{
    // Six significant digits: a float read from "1e-9" shows as 1e-09, not as
    // the double nearest to it.
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

Status checkRange(std::string_view what, double value, const Range& range)
{
    if (std::isfinite(value) && value >= range.min && value <= range.max) {
        return Done{};
    }
    const std::string unit = range.unit.empty() ? "" : " " + std::string(range.unit);
    return fail(std::string(what) + " must be between " + numberText(range.min) + " and " +
                numberText(range.max) + unit + ", not " + numberText(value));
}

} // namespace platefit::limits
