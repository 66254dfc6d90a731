// Reading the report's HTML page back in the tests: the values of its src and
// href attributes, a plate's section, its text without tags, and the bytes of
// a data: URI's base64.
#pragma once

#include <string>
#include <vector>

namespace platefit::test {

// Every src="..." and href="..." value (quoted either way or bare), src first.
std::vector<std::string> linkValues(const std::string& html);

// From "<section class="plate">" with "<h2>Plate N:" up to its "</section>"; empty when there is none.
std::string htmlPlateSection(const std::string& html, int number);

// The text a reader sees: tags dropped, the five character references read back.
std::string visibleText(const std::string& html);

// The bytes of base64 text (its '=' padding and what follows ignored).
std::string fromBase64(const std::string& text);

} // namespace platefit::test
