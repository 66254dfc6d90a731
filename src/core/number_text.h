// Numbers as the text people read in messages, reports and the viewer: the
// one place they are formatted.
#pragma once

#include <string>

namespace platefit {

// Fixed-point with `decimals` digits after the point: formatFixed(2.345, 1) is "2.3".
std::string formatFixed(double value, int decimals);

// The shortest of six significant digits ("%g"): 0.25, 300, 1e+07.
std::string formatShort(double value);

} // namespace platefit
