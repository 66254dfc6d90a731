// Range checks of numbers against the limits of limits.h, with one wording.
#include "core/limits.h"

#include <cmath>

#include "core/number_text.h"

namespace platefit::limits {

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
