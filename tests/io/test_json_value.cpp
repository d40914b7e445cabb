#include <catch2/catch.hpp>

#include "core/error.h"
#include "io/json_value.h"

using namespace ib;

namespace {
std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("malformed JSON reports line and column", "[io][json]") {
    const std::string text = "{\n  \"a\": 1,\n  \"b\": [1, 2,, 3]\n}\n";
    const std::string msg = error_of([&] { parse_json(text, "x.json"); });
    CHECK_THAT(msg, Catch::StartsWith("x.json:3:14: malformed JSON"));
}

TEST_CASE("a repeated key and a NUL byte are refused where they stand, not forgiven", "[io][json]") {
    // nlohmann keeps an object's last value for a repeated key and ends the
    // text at a NUL; the readers refuse both.
    CHECK(error_of([] { parse_json("{\"a\": 1,\n \"a\": 2}", "r.json"); }) ==
          "r.json:2:2: key \"a\" repeated in the object at / (a JSON object's keys must be unique)");
    CHECK_THAT(error_of([] { parse_json(R"({"a": [{"b": 1}, {"c~/": 1, "c~/": 2}]})", "r.json"); }),
               Catch::StartsWith("r.json:1:29: key \"c~/\" repeated in the object at /a/1 ("));
    CHECK(error_of([] { parse_json(R"({"a": {"b": 1}, "c": {"b": 2}})", "r.json"); }) == "no error");  // other objects
    CHECK(error_of([] { parse_json(std::string("{\"a\": 1}\0junk", 13), "n.json"); }) ==
          "n.json:1:9: malformed JSON: a NUL byte (JSON text holds none)");
    // Nesting deeper than the walk looks is still parsed (and our formats then refuse it).
    CHECK(error_of([] { parse_json(std::string(3000, '[') + std::string(3000, ']'), "d.json"); }) == "no error");
}

TEST_CASE("typed access names the JSON pointer", "[io][json]") {
    const auto j = parse_json(R"({"a": {"b~c/d": [1, "two"]}})", "f.json");
    JsonObject root(JsonValue(j, "f.json"));
    JsonObject a(root.get("a"));
    const JsonValue arr = a.get("b~c/d");
    CHECK(arr.at(0).number() == 1.0);
    CHECK(error_of([&] { arr.at(1).number(); }) == "f.json:/a/b~0c~1d/1: expected a number, found string");
}

TEST_CASE("unknown keys are errors at their pointer", "[io][json]") {
    const auto j = parse_json(R"({"known": 1, "typo": 2})", "f.json");
    JsonObject root(JsonValue(j, "f.json"));
    root.get("known");
    CHECK(error_of([&] { root.finish(); }) == "f.json:/typo: unknown key \"typo\"");
}

TEST_CASE("numbers that overflow to infinity are rejected where they stand", "[io][json][fp-unsafe]") {
    CHECK(error_of([] { parse_json("{\n \"x\": 1e999}", "f.json"); }) == "f.json:2:7: number out of range: 1e999");
}

TEST_CASE("range and integer checks", "[io][json]") {
    const auto j = parse_json(R"({"i": 2.5, "r": 7})", "f.json");
    JsonObject root(JsonValue(j, "f.json"));
    CHECK_THAT(error_of([&] { root.get("i").integer(); }), Catch::Contains("expected an integer"));
    CHECK_THAT(error_of([&] { root.get("r").number_in(0, 1); }), Catch::Contains("outside [0"));
}
