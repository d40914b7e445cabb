#include <catch2/catch.hpp>

#include "synth/strategy.h"

using namespace ib;

TEST_CASE("strategies parse from Δd,Δa,β[,sync]", "[synth][strategy]") {
    std::string err;
    auto s = parse_strategy("3,3,0.05", err);
    REQUIRE(s);
    CHECK(*s == Strategy{3, 3, 0.05, false});
    s = parse_strategy("0, 2, 0, sync", err);
    REQUIRE(s);
    CHECK(*s == Strategy{0, 2, 0.0, true});
    CHECK(format_strategy(*s) == "0,2,0,sync");
    for (const char* bad : {"3,3", "3,3,x", "-1,3,0", "3,3,0,async", "3.5,3,0", "3,3,2"}) {
        INFO(bad);
        CHECK_FALSE(parse_strategy(bad, err));
        CHECK_FALSE(err.empty());
    }
}
