// Text compared without regard to case: file extensions, header keys and values.
#pragma once

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>

namespace platefit {

// The text with its ASCII letters in lower case (other bytes unchanged).
inline std::string lowercase(std::string_view text)
{
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

} // namespace platefit
