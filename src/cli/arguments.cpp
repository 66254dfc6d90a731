// Parsing of subcommand options (see arguments.h).
#include "cli/arguments.h"

#include <charconv>
#include <cmath>

namespace platefit {

namespace {

// The whole of text as a finite number, or nothing.
std::optional<float> parseFloat(std::string_view text)
{
    float value = 0.0f;
    const char* end = text.data() + text.size();
    const auto [ptr, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc() || ptr != end || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

// "X,Y,Z": exactly three finite numbers.
std::optional<glm::vec3> parseVec3(std::string_view text)
{
    glm::vec3 result(0.0f);
    std::string_view rest = text;
    for (int axis = 0; axis < 3; ++axis) {
        const std::size_t comma = axis < 2 ? rest.find(',') : std::string_view::npos;
        const auto parsed = parseFloat(rest.substr(0, comma));
        if (!parsed || (axis < 2 && comma == std::string_view::npos) ||
            (axis == 2 && rest.find(',') != std::string_view::npos)) {
            return std::nullopt;
        }
        result[axis] = *parsed;
        rest = axis < 2 ? rest.substr(comma + 1) : std::string_view();
    }
    return result;
}

// Each of a point's numbers inside range; `what` names the point ("--center").
Status checkPoint(const std::string& what, const glm::vec3& point, const limits::Range& range)
{
    for (int axis = 0; axis < 3; ++axis) {
        if (Status checked = limits::checkRange(what + " " + "XYZ"[axis], point[axis], range); !checked) {
            return checked;
        }
    }
    return Done{};
}

} // namespace

Expected<Arguments> Arguments::parse(std::span<const std::string> words, std::span<const OptionSpec> options)
{
    Arguments arguments;
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string& word = words[i];
        if (word.rfind("--", 0) != 0 || word.size() == 2) {
            return fail("unexpected argument '" + word + "'");
        }
        const std::size_t equals = word.find('=');
        const std::string name = word.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
        const OptionSpec* spec = nullptr;
        for (const OptionSpec& option : options) {
            if (option.name == name) {
                spec = &option;
            }
        }
        if (!spec) {
            return fail("unknown option --" + name);
        }
        if (arguments.m_values.count(name)) {
            return fail("--" + name + " is given twice");
        }
        std::string value;
        if (equals != std::string::npos) {
            if (!spec->takesValue) {
                return fail("--" + name + " takes no value");
            }
            value = word.substr(equals + 1);
        } else if (spec->takesValue) {
            if (i + 1 == words.size()) {
                return fail("--" + name + " needs a value");
            }
            value = words[++i];
        }
        arguments.m_values[name] = value;
    }
    return arguments;
}

const std::string* Arguments::value(std::string_view name) const
{
    const auto it = m_values.find(std::string(name));
    return it == m_values.end() ? nullptr : &it->second;
}

Expected<std::string> Arguments::required(std::string_view name) const
{
    const std::string* text = value(name);
    if (!text) {
        return fail("missing --" + std::string(name));
    }
    if (text->empty()) {
        return fail("--" + std::string(name) + " is empty");
    }
    return *text;
}

Expected<float> Arguments::number(std::string_view name, float fallback, const limits::Range& range) const
{
    const std::string* text = value(name);
    if (!text) {
        return fallback;
    }
    const auto parsed = parseFloat(*text);
    if (!parsed) {
        return fail("--" + std::string(name) + ": expected a number, got '" + *text + "'");
    }
    if (Status checked = limits::checkRange("--" + std::string(name), *parsed, range); !checked) {
        return Error{checked.error()};
    }
    return *parsed;
}

Expected<int> Arguments::integer(std::string_view name, int fallback, const limits::Range& range) const
{
    const std::string* text = value(name);
    if (!text) {
        return fallback;
    }
    int parsed = 0;
    const char* end = text->data() + text->size();
    const auto [ptr, error] = std::from_chars(text->data(), end, parsed);
    if (error != std::errc() || ptr != end || text->empty()) {
        return fail("--" + std::string(name) + ": expected a whole number, got '" + *text + "'");
    }
    if (Status checked = limits::checkRange("--" + std::string(name), parsed, range); !checked) {
        return Error{checked.error()};
    }
    return parsed;
}

Expected<glm::vec3> Arguments::vec3(std::string_view name, const limits::Range& range) const
{
    auto text = required(name);
    if (!text) {
        return Error{text.error()};
    }
    const auto parsed = parseVec3(*text);
    if (!parsed) {
        return fail("--" + std::string(name) + ": expected X,Y,Z (three numbers in mm), got '" + *text + "'");
    }
    if (Status checked = checkPoint("--" + std::string(name), *parsed, range); !checked) {
        return Error{checked.error()};
    }
    return *parsed;
}

Expected<Arguments::TwoTriples> Arguments::twoTriples(std::string_view name, std::string_view form,
                                                      const Triple& first, const Triple& second) const
{
    auto text = required(name);
    if (!text) {
        return Error{text.error()};
    }
    std::size_t third = 0;
    for (int comma = 0; comma < 3 && third != std::string::npos; ++comma) {
        third = text->find(',', comma == 0 ? 0 : third + 1);
    }
    const std::string option = "--" + std::string(name);
    const auto firstValue = third == std::string::npos ? std::nullopt : parseVec3(text->substr(0, third));
    const auto secondValue = third == std::string::npos ? std::nullopt : parseVec3(text->substr(third + 1));
    if (!firstValue || !secondValue) {
        return fail(option + ": expected " + std::string(form) + " (six numbers), got '" + *text + "'");
    }
    for (const auto& [triple, value] : {std::pair{&first, *firstValue}, std::pair{&second, *secondValue}}) {
        if (Status checked = checkPoint(option + " " + std::string(triple->name), value, triple->range);
            !checked) {
            return Error{checked.error()};
        }
    }
    return TwoTriples{*firstValue, *secondValue};
}

Expected<std::vector<glm::vec3>> Arguments::points(std::string_view name, const limits::Range& range) const
{
    auto text = required(name);
    if (!text) {
        return Error{text.error()};
    }
    std::vector<glm::vec3> result;
    std::string_view rest = *text;
    for (std::size_t index = 1;; ++index) {
        const std::size_t colon = rest.find(':');
        const std::string point = "--" + std::string(name) + " point " + std::to_string(index);
        const auto parsed = parseVec3(rest.substr(0, colon));
        if (!parsed) {
            return fail(point + " '" + std::string(rest.substr(0, colon)) +
                        "' is not X,Y,Z (three numbers in mm); points are separated by ':'");
        }
        if (Status checked = checkPoint(point, *parsed, range); !checked) {
            return Error{checked.error()};
        }
        result.push_back(*parsed);
        if (colon == std::string_view::npos) {
            return result;
        }
        rest = rest.substr(colon + 1);
    }
}

} // namespace platefit
