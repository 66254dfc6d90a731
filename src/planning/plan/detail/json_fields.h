// Reading fields of a JSON file safely: the text is checked for nesting depth
// before it is parsed and every exception of the parser becomes a message;
// fields are read with their types and ranges checked (64-bit integers never
// wrap, numbers past float are refused), and messages describe a bad value in
// a few words, never by dumping it (which recurses).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "core/expected.h"
#include "core/limits.h"

namespace platefit {

// What a value is, for messages: a scalar as it reads (strings cut at 40
// bytes), a container by its kind and size.
std::string describeJson(const nlohmann::json& value);

// Parses text after checking that it nests at most limits::kMaxJsonDepth deep;
// every failure is "cannot read WHAT: ..." (`what` is "plan 'x.json'").
Expected<nlohmann::json> parseJsonText(std::string_view text, const std::string& what);

// Reads fields of a parsed document checking their types and ranges; each
// message names the file ("plan 'x.json'") and where in it the field sits
// ("plates[1].centre").
class JsonFieldReader {
public:
    explicit JsonFieldReader(std::string file) : m_file(std::move(file)) {}

    Error problem(const std::string& where, const std::string& what) const
    {
        return fail(m_file + ": " + where + " " + what);
    }

    // A required field (fallback empty) or an optional one with its default.
    template <class T>
    Expected<T> get(const nlohmann::json& object, const std::string& prefix, const char* name,
                    std::optional<T> fallback = std::nullopt) const
    {
        const auto it = object.find(name);
        if (it == object.end()) {
            if (fallback) {
                return *fallback;
            }
            return problem(prefix + name, "is missing");
        }
        return read<T>(*it, prefix + name);
    }

    template <class T> Expected<T> read(const nlohmann::json& value, const std::string& where) const
    {
        if constexpr (std::is_same_v<T, float>) {
            // Any number that float holds; each field checks its own range after.
            if (value.is_number() && std::isfinite(value.get<double>()) &&
                std::fabs(value.get<double>()) <= double(std::numeric_limits<float>::max())) {
                return float(value.get<double>());
            }
            return problem(where, "must be a number, not " + describeJson(value));
        } else if constexpr (std::is_same_v<T, int>) {
            // Read as 64 bits and range-checked: 4294967297 must not wrap to 1.
            const bool fits =
                value.is_number_unsigned()
                    ? value.get<std::uint64_t>() <= std::uint64_t(std::numeric_limits<int>::max())
                    : value.is_number_integer() &&
                          value.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                          value.get<std::int64_t>() <= std::numeric_limits<int>::max();
            if (fits) {
                return int(value.get<std::int64_t>());
            }
            return problem(
                where, "must be an integer from " + std::to_string(std::numeric_limits<int>::min()) + " to " +
                           std::to_string(std::numeric_limits<int>::max()) + ", not " + describeJson(value));
        } else if constexpr (std::is_same_v<T, bool>) {
            if (value.is_boolean()) {
                return value.get<bool>();
            }
            return problem(where, "must be true or false, not " + describeJson(value));
        } else if constexpr (std::is_same_v<T, std::string>) {
            if (value.is_string()) {
                return value.get<std::string>();
            }
            return problem(where, "must be a string, not " + describeJson(value));
        } else if constexpr (std::is_same_v<T, glm::vec3>) {
            if (value.is_array() && value.size() == 3) {
                glm::vec3 v(0.0f);
                for (int k = 0; k < 3; ++k) {
                    auto component =
                        read<float>(value[std::size_t(k)], where + "[" + std::to_string(k) + "]");
                    if (!component) {
                        return Error{component.error()};
                    }
                    v[k] = *component;
                }
                return v;
            }
            return problem(where, "must be an array of 3 numbers, not " + describeJson(value));
        } else {
            static_assert(std::is_same_v<T, const nlohmann::json*>, "no reader for this type");
            return &value;
        }
    }

    // A number that is also inside range (limits.h).
    Expected<float> inRange(const Expected<float>& value, const std::string& where,
                            const limits::Range& range) const
    {
        if (!value) {
            return value;
        }
        if (Status checked = limits::checkRange(where, *value, range); !checked) {
            return fail(m_file + ": " + checked.error());
        }
        return value;
    }

    Expected<glm::vec3> inRange(const Expected<glm::vec3>& value, const std::string& where,
                                const limits::Range& range) const
    {
        for (int k = 0; value && k < 3; ++k) {
            if (auto checked =
                    inRange(Expected<float>((*value)[k]), where + "[" + std::to_string(k) + "]", range);
                !checked) {
                return Error{checked.error()};
            }
        }
        return value;
    }

    // An object or array field: the json itself, checked for its kind.
    Expected<const nlohmann::json*> container(const nlohmann::json& object, const std::string& prefix,
                                              const char* name, bool array) const
    {
        auto value = get<const nlohmann::json*>(object, prefix, name);
        if (value && (array ? !(*value)->is_array() : !(*value)->is_object())) {
            return problem(prefix + name, array ? "must be an array" : "must be an object");
        }
        return value;
    }

private:
    std::string m_file;
};

} // namespace platefit
