// The report's number formats (see report_format.h).
#include "report/detail/report_format.h"

#include "core/number_text.h"

namespace platefit {

std::string cellNumber(double value, int decimals)
{
    // "-0.00" says nothing "0.00" does not.
    std::string result = fixedText(value, decimals);
    if (result.starts_with('-') && result.find_first_not_of("-0.") == std::string::npos) {
        result.erase(0, 1);
    }
    return result;
}

std::string mmText(double value) { return cellNumber(value, 2) + " mm"; }

std::string degreesText(double value) { return cellNumber(value, 1) + "°"; }

std::string percentText(double share) { return cellNumber(100.0 * share, 1) + " %"; }

std::string pointText(const nlohmann::json& xyz)
{
    if (!xyz.is_array() || xyz.size() != 3) {
        return "—";
    }
    return cellNumber(xyz[0].get<double>(), 2) + ", " + cellNumber(xyz[1].get<double>(), 2) + ", " +
           cellNumber(xyz[2].get<double>(), 2);
}

} // namespace platefit
