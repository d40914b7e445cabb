#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/parsed.h"

using namespace ib;

TEST_CASE("a parsed value is the value, or where and what went wrong with what came before", "[core][parsed]") {
    const Parsed<int> good = 7;
    REQUIRE(good);
    CHECK(*good == 7);
    CHECK(good == 7);
    CHECK_FALSE(good == 8);
    CHECK(good.value_or(1) == 7);

    const Parsed<std::vector<int>> bad(ParseError{5, "expected a number"}, std::vector<int>{1, 2});
    REQUIRE_FALSE(bad);
    CHECK(bad.error().offset == 5);
    CHECK(bad.error().message == "expected a number");
    CHECK(bad.value() == std::vector<int>{1, 2});  // what was read before the error
    CHECK(bad->size() == 2);
    CHECK_FALSE(bad == std::vector<int>{1, 2});    // a partial value is not a match
    CHECK(bad.value_or({9}) == std::vector<int>{9});

    const Parsed<double> none = ParseError{0, "empty"};
    CHECK_FALSE(none.ok());
    CHECK(*none == 0.0);
}
