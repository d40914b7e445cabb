// The one way a value parser reports: text in, a Parsed<T> out. A value
// parser reads a fragment (an SVG attribute, a colour, a strategy) and knows
// no file; on malformed text it says where in the text (a byte offset) and
// what was wrong, and keeps what it read before the error where the format's
// error rule uses it (SVG path data and number lists render up to the error).
// File readers (io/) turn that into an ib::Error naming the file and its
// line:col or JSON pointer (core/error.h), or a warning where SVG says to
// carry on.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace ib {

struct ParseError {
    size_t offset = 0;    // byte offset of the error in the parsed text
    std::string message;  // what was wrong there
};

template <class T>
class Parsed {
public:
    Parsed(T value) : value_(std::move(value)) {}  // the whole text read
    // Malformed text; `partial` is what was read before the error.
    Parsed(ParseError error, T partial = T()) : value_(std::move(partial)), error_(std::move(error)) {}

    bool ok() const { return !error_; }
    explicit operator bool() const { return ok(); }
    // The value when ok(); else what was read before the error (or T()).
    const T& value() const { return value_; }
    const T& operator*() const { return value_; }
    const T* operator->() const { return &value_; }
    T value_or(T fallback) const { return ok() ? value_ : std::move(fallback); }
    // Where and what; only when !ok().
    const ParseError& error() const { return *error_; }

    friend bool operator==(const Parsed& p, const T& v) { return p.ok() && p.value_ == v; }

private:
    T value_;
    std::optional<ParseError> error_;
};

}  // namespace ib
