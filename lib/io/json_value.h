// Strict, located access to JSON documents: every value knows its JSON
// pointer, wrong types / non-finite numbers / unknown keys are Input errors
// naming the file and the pointer (like pbrt's ReportUnused for parameters).
#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace ib {

// Parses JSON text; a syntax error becomes an Input error at file:line:col.
nlohmann::json parse_json(const std::string& text, const std::string& filename);

// A located view of one JSON value.
class JsonValue {
public:
    JsonValue(const nlohmann::json& j, std::string file, std::string pointer = "")
        : j_(&j), file_(std::move(file)), pointer_(std::move(pointer)) {}

    const nlohmann::json& raw() const { return *j_; }
    const std::string& pointer() const { return pointer_; }
    const std::string& file() const { return file_; }
    FileLoc loc() const { return FileLoc{file_, 0, 0, pointer_.empty() ? "/" : pointer_}; }
    [[noreturn]] void fail(const std::string& message) const;

    bool is_object() const { return j_->is_object(); }
    bool is_array() const { return j_->is_array(); }
    bool is_string() const { return j_->is_string(); }

    double number() const;                  // finite number
    double number_in(double lo, double hi) const;
    long integer() const;                   // integral number
    long integer_in(long lo, long hi) const;
    bool boolean() const;
    std::string string() const;
    size_t array_size() const;               // requires an array
    JsonValue at(size_t i) const;            // requires an array

private:
    const nlohmann::json* j_;
    std::string file_;
    std::string pointer_;
    friend class JsonObject;
};

// A JSON object whose keys are consumed one by one; finish() reports the
// first key nobody asked for.
class JsonObject {
public:
    explicit JsonObject(const JsonValue& v);

    bool has(const std::string& key) const;
    JsonValue get(const std::string& key);  // required key
    // Optional keys: has(), or the fallback when absent.
    bool boolean_or(const std::string& key, bool fallback);
    std::string string_or(const std::string& key, const std::string& fallback);

    // Checks the "format" and "version" fields of a versioned document.
    void expect_format(const std::string& format, long max_version);
    void finish() const;
    const JsonValue& value() const { return v_; }

private:
    JsonValue v_;
    std::set<std::string> used_;
};

// RFC 6901 escaping of one reference token.
std::string json_pointer_token(const std::string& key);

}  // namespace ib
