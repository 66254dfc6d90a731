// Bytes as base64 text (RFC 4648, with '=' padding): the report's pictures
// inside its HTML page, as data: URIs.
#pragma once

#include <string>
#include <string_view>

namespace platefit {

std::string base64(std::string_view bytes);

} // namespace platefit
