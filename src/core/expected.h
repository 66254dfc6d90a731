// Errors as values: where failure is expected (bad files, placements that do not
// fit) functions return Expected<T>, holding either the value or a message a
// person can read ("cannot read 'x.stl': file ends after 1200 of 5000 triangles").
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace platefit {

struct Error {
    std::string message;
};

// The value of a Status that succeeded: there is nothing more to say.
struct Done {};

template <class T> class Expected {
public:
    Expected(T value) : m_state(std::move(value)) {}
    Expected(Error error) : m_state(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(m_state); }
    explicit operator bool() const { return ok(); }

    T& value() &
    {
        requireValue();
        return std::get<T>(m_state);
    }
    const T& value() const&
    {
        requireValue();
        return std::get<T>(m_state);
    }
    T&& value() &&
    {
        requireValue();
        return std::get<T>(std::move(m_state));
    }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

    // The message of a failed result; calling it on a success is a programming error.
    const std::string& error() const
    {
        if (ok()) {
            throw std::logic_error("Expected::error() called on a value");
        }
        return std::get<Error>(m_state).message;
    }

private:
    void requireValue() const
    {
        if (!ok()) {
            throw std::logic_error("Expected::value() called on an error: " +
                                   std::get<Error>(m_state).message);
        }
    }

    std::variant<T, Error> m_state;
};

using Status = Expected<Done>;

inline Error fail(std::string message) { return Error{std::move(message)}; }

} // namespace platefit
