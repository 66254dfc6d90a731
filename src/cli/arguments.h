// Command-line options of a subcommand: `--name value`, `--name=value` and
// `--flag`, checked against the options the subcommand knows. Every message
// names the option so the user knows what to fix.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "core/limits.h"

namespace platefit {

struct OptionSpec {
    std::string_view name; // without the leading "--"
    bool takesValue = true;
};

class Arguments {
public:
    // Fails on an unknown option, a missing value, a repeated option or a stray word.
    static Expected<Arguments> parse(std::span<const std::string> words, std::span<const OptionSpec> options);

    bool flag(std::string_view name) const { return m_values.count(std::string(name)) != 0; }
    // nullptr when the option was not given.
    const std::string* value(std::string_view name) const;

    Expected<std::string> required(std::string_view name) const;
    // Absent options give the fallback; malformed ones, and numbers outside
    // their documented range (limits.h), an error naming the option.
    Expected<float> number(std::string_view name, float fallback, const limits::Range& range) const;
    Expected<int> integer(std::string_view name, int fallback, const limits::Range& range) const;
    // "X,Y,Z", each number inside range.
    Expected<glm::vec3> vec3(std::string_view name, const limits::Range& range) const;
    // "A,B,C,D,E,F": two triples, each inside its range. Messages name them as
    // `form` (how help writes the value) and the triples' names ("--move turn X").
    struct Triple {
        std::string_view name;
        const limits::Range& range;
    };
    struct TwoTriples {
        glm::vec3 first{0.0f};
        glm::vec3 second{0.0f};
    };
    Expected<TwoTriples> twoTriples(std::string_view name, std::string_view form, const Triple& first,
                                    const Triple& second) const;
    // "X,Y,Z:X,Y,Z[:...]", a polyline of one or more points, each number inside range.
    Expected<std::vector<glm::vec3>> points(std::string_view name, const limits::Range& range) const;

private:
    std::map<std::string, std::string> m_values; // flags map to ""
};

} // namespace platefit
