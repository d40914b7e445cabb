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
