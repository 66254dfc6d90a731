// Safe JSON parsing and value descriptions (see json_fields.h).
#include "planning/plan/detail/json_fields.h"

#include "core/number_text.h"

namespace platefit {

namespace {

using nlohmann::json;

// How deep arrays and objects nest in a JSON text (strings skipped), counted
// before parsing so that nothing recursive ever meets a hostile depth.
bool nestsDeeperThan(std::string_view text, int limit)
{
    int depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            i += c == '\\' ? 1 : 0;
            inString = c != '"';
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > limit) {
                return true;
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return false;
}

} // namespace

// What a value is, for messages: a scalar as it reads (strings cut short), a
// container by its kind and size. Never recursive (a value may nest 100 000
// deep) and never long.
std::string describeJson(const json& value)
{
    switch (value.type()) {
    case json::value_t::array: return "an array of " + std::to_string(value.size()) + " items";
    case json::value_t::object: return "an object of " + std::to_string(value.size()) + " fields";
    case json::value_t::string: {
        const std::string& text = value.get_ref<const std::string&>();
        return "\"" + text.substr(0, 40) + (text.size() > 40 ? "...\"" : "\"");
    }
    case json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case json::value_t::null: return "null";
    case json::value_t::number_integer: return std::to_string(value.get<std::int64_t>());
    case json::value_t::number_unsigned: return std::to_string(value.get<std::uint64_t>());
    case json::value_t::number_float: return numberText(value.get<double>());
    default: return "a value of another kind";
    }
}

Expected<json> parseJsonText(std::string_view text, const std::string& what)
{
    if (nestsDeeperThan(text, limits::kMaxJsonDepth)) {
        return fail("cannot read " + what + ": arrays or objects nest deeper than " +
                    std::to_string(limits::kMaxJsonDepth) + " levels");
    }
    try {
        return json::parse(text);
    } catch (const json::parse_error& error) {
        // The library reports bad input by exception; here it becomes a message.
        return fail("cannot read " + what + ": not valid JSON (at byte " + std::to_string(error.byte) + ")");
    } catch (const json::exception& error) {
        // out_of_range.406: a number such as 1e400 that no double holds.
        return fail("cannot read " + what + ": a number is out of range (" +
                    std::string(error.what()).substr(0, 120) + ")");
    }
}

} // namespace platefit
