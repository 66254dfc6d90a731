// Numbers as the text people read in messages, reports and the viewer: the
// one place they are formatted.
#pragma once

#include <string>

namespace platefit {

// `significant` digits (six unless told), as short as they go ("%g"): 0.25,
// 300, 1e-09. A float read from "1e-9" shows as 1e-09, not as the double
// nearest to it.
std::string numberText(double value, int significant = 6);

// Fixed-point with `decimals` digits after the point: fixedText(2.345, 1) is "2.3".
std::string fixedText(double value, int decimals);

// The shortest decimal that reads back as the same float, as a double: a
// threshold of 2.9 is written to JSON as 2.9, not as 2.9000000953674316.
double shortestDecimal(float value);

} // namespace platefit
