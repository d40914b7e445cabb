#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>

#include "synth/strategy.h"

using namespace ib;

TEST_CASE("strategies parse from Δd,Δa,β[,sync]", "[synth][strategy]") {
    auto s = parse_strategy("3,3,0.05");
    REQUIRE(s);
    CHECK(*s == Strategy{3, 3, 0.05, false});
    s = parse_strategy("0, 2, 0, sync");
    REQUIRE(s);
    CHECK(*s == Strategy{0, 2, 0.0, true});
    CHECK(format_strategy(*s) == "0,2,0,sync");
    struct Bad {
        const char* text;
        size_t offset;  // of the bad field
    };
    for (const Bad& bad : {Bad{"3,3", 0}, Bad{"3,3,x", 4}, Bad{"-1,3,0", 0}, Bad{"3,3,0, async", 7},
                           Bad{"3, 3.5,0", 3}, Bad{"3,3,2", 4}}) {
        INFO(bad.text);
        const Parsed<Strategy> p = parse_strategy(bad.text);
        REQUIRE_FALSE(p);
        CHECK(p.error().offset == bad.offset);
        CHECK_FALSE(p.error().message.empty());
    }
}

TEST_CASE("the strategy state keeps appearing strokes Δa frames and holds disappearing ones back Δd", "[synth][strategy]") {
    // Candidates 0, 1 of key stroke 0; candidate 2 of key stroke 1.
    StrategyState state(Strategy{2, 3, 0.0, true}, 9, {0, 0, 1}, 2);
    CHECK_FALSE(state.kept(0, 0));
    CHECK_FALSE(state.held_back(0, 0));
    state.update(0, {1, 0, 0});  // candidate 0 appears at frame 0: kept through frame 2 (sync)
    CHECK(state.kept(0, 1));
    CHECK(state.kept(0, 2));
    CHECK_FALSE(state.kept(0, 3));
    CHECK_FALSE(state.kept(1, 1));
    state.update(1, {1, 0, 0});
    state.update(2, {1, 0, 0});
    state.update(3, {0, 0, 1});  // candidate 0 and its key stroke disappear at frame 3
    // Δd = 2: away at frames 3 and 4 (last shown at frame 2), free at frame 5.
    CHECK(state.held_back(0, 4));
    CHECK_FALSE(state.held_back(0, 5));
    // Its sibling was never shown, but their key stroke was.
    CHECK_FALSE(state.held_back(1, 4));
    CHECK(state.key_stroke_held_back(1, 4));
    CHECK_FALSE(state.key_stroke_held_back(2, 4));
    // A shown candidate is not held back, whatever came before.
    CHECK_FALSE(state.held_back(2, 4));
}

TEST_CASE("desynchronized lifetimes start below Δa and follow the seed", "[synth][strategy]") {
    const size_t n = 64;
    auto first_lifetimes = [&](uint64_t seed) {
        StrategyState state(Strategy{0, 4, 0.0, false}, seed, std::vector<size_t>(n, 0), 1);
        state.update(0, std::vector<char>(n, 1));
        std::vector<int> lifetime(n, 0);
        for (size_t g = 0; g < n; ++g)
            while (state.kept(g, lifetime[g] + 1)) ++lifetime[g];
        return lifetime;
    };
    const std::vector<int> a = first_lifetimes(1);
    CHECK(a == first_lifetimes(1));
    CHECK(a != first_lifetimes(2));
    CHECK(*std::min_element(a.begin(), a.end()) == 0);
    CHECK(*std::max_element(a.begin(), a.end()) == 3);
}

TEST_CASE("β perturbs kept strokes by a seeded linear map, bounded on average", "[synth][strategy]") {
    std::vector<Vec2> line;
    for (int i = 0; i < 21; ++i) line.push_back({10.0 * i, 0.0});
    const StrategyState none(Strategy{3, 3, 0.0, false}, 1, {0}, 1);
    CHECK(none.perturbed(0, 4, line, 1e9) == line);
    const StrategyState state(Strategy{3, 3, 0.2, false}, 1, {0}, 1);
    const auto free = state.perturbed(0, 4, line, std::numeric_limits<double>::infinity());
    CHECK(free == state.perturbed(0, 4, line, std::numeric_limits<double>::infinity()));
    CHECK(free != state.perturbed(0, 5, line, std::numeric_limits<double>::infinity()));
    auto mean_move = [&](const std::vector<Vec2>& p) {
        double m = 0;
        for (size_t i = 0; i < p.size(); ++i) m += glm::length(p[i] - line[i]);
        return m / double(p.size());
    };
    REQUIRE(mean_move(free) > 1.0);  // β = 0.2 on a 200 px line moves it by several px
    const auto bounded = state.perturbed(0, 4, line, 0.5);
    CHECK(mean_move(bounded) == Approx(0.5).epsilon(1e-9));
    CHECK(bounded[10] == line[10]);  // about the middle point
}
