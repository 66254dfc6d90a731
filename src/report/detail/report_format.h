// How the report writes numbers and points: one way everywhere,
// so a surgeon reads every length alike (mm, two decimals) and every angle
// alike (degrees, one decimal).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace platefit {

std::string cellNumber(double value, int decimals); // fixedText, but never "-0.00"
std::string mmText(double value);                   // "0.06 mm"
std::string degreesText(double value);              // "6.9°"
std::string percentText(double share);              // 0.975 -> "97.5 %"
std::string pointText(const nlohmann::json& xyz);   // [1, 2, 3] -> "1.00, 2.00, 3.00"

} // namespace platefit
