// The HTML report tests' readers (see html_checks.h).
#include "report/html_checks.h"

#include <algorithm>
#include <cctype>

namespace platefit::test {

std::vector<std::string> linkValues(const std::string& html)
{
    // By hand, not std::regex: its recursion overflows the stack on a picture's long data: URI.
    std::string lower = html;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    std::vector<std::string> values;
    for (const std::string name : {"src", "href"}) {
        for (std::size_t at = lower.find(name); at != std::string::npos; at = lower.find(name, at + 1)) {
            const bool word = at == 0 || std::isalnum(static_cast<unsigned char>(lower[at - 1])) == 0;
            // In a tag: escaped text ("&lt;img src=x") holds no '<'.
            const std::size_t open = lower.rfind('<', at);
            const std::size_t close = lower.rfind('>', at);
            const bool inTag = open != std::string::npos && (close == std::string::npos || close < open);
            std::size_t i = lower.find_first_not_of(" \t\n", at + name.size());
            if (!word || !inTag || i == std::string::npos || lower[i] != '=') {
                continue;
            }
            i = lower.find_first_not_of(" \t\n", i + 1);
            if (i == std::string::npos) {
                continue;
            }
            const bool quoted = lower[i] == '"' || lower[i] == '\'';
            const std::size_t start = quoted ? i + 1 : i;
            const std::size_t end = quoted ? html.find(lower[i], start) : html.find_first_of(" \t\n>", start);
            values.push_back(html.substr(start, end == std::string::npos ? std::string::npos : end - start));
        }
    }
    return values;
}

std::string htmlPlateSection(const std::string& html, int number)
{
    const std::size_t title = html.find("<h2>Plate " + std::to_string(number) + ":");
    if (title == std::string::npos) {
        return {};
    }
    const std::size_t start = html.rfind("<section", title);
    const std::size_t end = html.find("</section>", title);
    if (start == std::string::npos || end == std::string::npos) {
        return {};
    }
    return html.substr(start, end - start);
}

std::string visibleText(const std::string& html)
{
    std::string text;
    bool inTag = false;
    for (const char c : html) {
        if (c == '<' || c == '>') {
            inTag = c == '<';
        } else if (!inTag) {
            text += c;
        }
    }
    for (const auto& [reference, character] :
         {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}}) {
        for (std::size_t at = text.find(reference); at != std::string::npos;
             at = text.find(reference, at + 1)) {
            text.replace(at, std::string_view(reference).size(), character);
        }
    }
    return text;
}

std::string fromBase64(const std::string& text)
{
    static constexpr std::string_view alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string bytes;
    unsigned bits = 0;
    int count = 0;
    for (const char c : text) {
        const std::size_t value = alphabet.find(c);
        if (value == std::string_view::npos) {
            break;
        }
        bits = (bits << 6) | static_cast<unsigned>(value);
        count += 6;
        if (count >= 8) {
            count -= 8;
            bytes += static_cast<char>((bits >> count) & 0xff);
        }
    }
    return bytes;
}

} // namespace platefit::test
