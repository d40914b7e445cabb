#include "io/json_value.h"

#include <cmath>
#include <set>
#include <vector>

#include <simdjson.h>

#include "io/text_file.h"

namespace ib {

namespace {

namespace od = simdjson::ondemand;

// The first key an object of `v` repeats, its offset in `text` and the
// path (keys and indices) of that object; false when none does. Nesting
// past kWalkDepth, or any error of simdjson's, ends the walk (nlohmann has
// read the text, and no format of ours nests that deep).
constexpr size_t kWalkDepth = 256;
bool repeated_key(od::value v, const char* text, std::vector<std::string>& path, size_t& offset, std::string& key) {
    od::json_type type;
    if (path.size() > kWalkDepth || v.type().get(type)) return false;
    if (type == od::json_type::array) {
        od::array a;
        if (v.get_array().get(a)) return false;
        size_t i = 0;
        for (auto element : a) {
            od::value e;
            od::json_type t;
            if (element.get(e) || e.type().get(t)) return false;
            const size_t index = i++;
            if (t != od::json_type::array && t != od::json_type::object) continue;  // a number of a point: nothing inside
            path.push_back(std::to_string(index));
            if (repeated_key(e, text, path, offset, key)) return true;
            path.pop_back();
        }
    } else if (type == od::json_type::object) {
        od::object o;
        if (v.get_object().get(o)) return false;
        std::set<std::string, std::less<>> keys;
        for (auto result : o) {
            od::field field;
            if (std::move(result).get(field)) return false;
            const char* raw_key = field.key().raw();  // before unescaping, which takes it
            std::string_view k;
            if (field.unescaped_key().get(k)) return false;
            if (!keys.emplace(k).second) {
                offset = size_t(raw_key - text) - 1;  // at the key's opening quote
                key = std::string(k);
                return true;
            }
            path.emplace_back(k);
            if (repeated_key(field.value(), text, path, offset, key)) return true;
            path.pop_back();
        }
    }
    return false;
}

// nlohmann keeps an object's last value for a repeated key, silently, and
// ends the text at a NUL byte: both are refused here, with where they are.
void refuse_what_nlohmann_forgives(const std::string& text, const std::string& filename) {
    int line = 0, column = 0;
    if (const size_t nul = text.find('\0'); nul != std::string::npos) {
        line_column(text, nul, line, column);
        throw input_error({filename, line, column}, "malformed JSON: a NUL byte (JSON text holds none)");
    }
    const simdjson::padded_string padded(text);
    od::parser parser;
    od::document doc;
    od::value root;
    if (parser.iterate(padded).get(doc) || doc.get_value().get(root)) return;
    size_t offset = 0;
    std::vector<std::string> path;
    std::string key, pointer;
    if (!repeated_key(root, padded.data(), path, offset, key)) return;
    for (const std::string& token : path) pointer += "/" + json_pointer_token(token);
    line_column(text, offset, line, column);
    throw input_error({filename, line, column}, "key \"" + key + "\" repeated in the object at " +
                                                   (pointer.empty() ? "/" : pointer) + " (a JSON object's keys must be unique)");
}

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& filename) {
    try {
        nlohmann::json j = nlohmann::json::parse(text);
        refuse_what_nlohmann_forgives(text, filename);
        return j;
    } catch (const nlohmann::json::parse_error& e) {
        int line = 0, column = 0;
        // nlohmann's byte is 1-based and points at the offending character.
        line_column(text, e.byte > 0 ? e.byte - 1 : 0, line, column);
        std::string what = e.what();
        // Keep the part after "parse error at line L, column C: ".
        const size_t colon = what.find(": ", what.find("parse error"));
        if (colon != std::string::npos) what = what.substr(colon + 2);
        throw input_error({filename, line, column}, "malformed JSON: " + what);
    } catch (const nlohmann::json::out_of_range& e) {
        // A number too large for a double ("1e999"); locate its text.
        const std::string what = e.what();
        const size_t q0 = what.find('\''), q1 = what.rfind('\'');
        int line = 0, column = 0;
        std::string token;
        if (q0 != std::string::npos && q1 > q0) {
            token = what.substr(q0 + 1, q1 - q0 - 1);
            const size_t at = text.find(token);
            if (at != std::string::npos) line_column(text, at, line, column);
        }
        throw input_error({filename, line, column}, "number out of range: " + token);
    }
}

std::string json_pointer_token(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

void JsonValue::fail(const std::string& message) const { throw input_error(loc(), message); }

static const char* type_name(const nlohmann::json& j) { return j.type_name(); }

double JsonValue::number() const {
    if (!j_->is_number()) fail(std::string("expected a number, found ") + type_name(*j_));
    const double v = j_->get<double>();
    if (!std::isfinite(v)) fail("number is not finite");
    return v;
}

// `v` when within [lo, hi], else the Input error "KIND v is outside [lo, hi]".
template <class T>
static T within(const JsonValue& value, const char* kind, T v, T lo, T hi) {
    if (v < lo || v > hi)
        value.fail(std::string(kind) + " " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "]");
    return v;
}

double JsonValue::number_in(double lo, double hi) const { return within(*this, "number", number(), lo, hi); }

long JsonValue::integer() const {
    const double v = number();
    if (v != std::floor(v) || std::fabs(v) > 9e15) fail("expected an integer");
    return long(v);
}

long JsonValue::integer_in(long lo, long hi) const { return within(*this, "integer", integer(), lo, hi); }

bool JsonValue::boolean() const {
    if (!j_->is_boolean()) fail(std::string("expected true or false, found ") + type_name(*j_));
    return j_->get<bool>();
}

std::string JsonValue::string() const {
    if (!j_->is_string()) fail(std::string("expected a string, found ") + type_name(*j_));
    return j_->get<std::string>();
}

size_t JsonValue::array_size() const {
    if (!j_->is_array()) fail(std::string("expected an array, found ") + type_name(*j_));
    return j_->size();
}

JsonValue JsonValue::at(size_t i) const {
    array_size();
    return JsonValue((*j_)[i], file_, pointer_ + "/" + std::to_string(i));
}

JsonObject::JsonObject(const JsonValue& v) : v_(v) {
    if (!v.raw().is_object()) v.fail(std::string("expected an object, found ") + type_name(v.raw()));
}

bool JsonObject::has(const std::string& key) const { return v_.raw().contains(key); }

JsonValue JsonObject::get(const std::string& key) {
    const std::string ptr = v_.pointer_ + "/" + json_pointer_token(key);
    auto it = v_.raw().find(key);
    if (it == v_.raw().end()) throw input_error(v_.loc(), "missing required key \"" + key + "\"");
    used_.insert(key);
    return JsonValue(*it, v_.file_, ptr);
}

bool JsonObject::boolean_or(const std::string& key, bool fallback) {
    return has(key) ? get(key).boolean() : fallback;
}
std::string JsonObject::string_or(const std::string& key, const std::string& fallback) {
    return has(key) ? get(key).string() : fallback;
}

void JsonObject::expect_format(const std::string& format, long max_version) {
    const JsonValue f = get("format");
    if (f.string() != format) f.fail("expected format \"" + format + "\", found \"" + f.string() + "\"");
    const JsonValue v = get("version");
    const long version = v.integer();
    if (version < 1 || version > max_version)
        v.fail("unsupported version " + std::to_string(version) + " (this build reads up to " +
               std::to_string(max_version) + ")");
}

void JsonObject::finish() const {
    for (auto it = v_.raw().begin(); it != v_.raw().end(); ++it) {
        if (!used_.count(it.key()))
            throw input_error(FileLoc{v_.file_, 0, 0, v_.pointer_ + "/" + json_pointer_token(it.key())},
                              "unknown key \"" + it.key() + "\"");
    }
}

}  // namespace ib
