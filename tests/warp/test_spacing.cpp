#include <catch2/catch.hpp>

#include "warp/spacing.h"

using namespace ib;

TEST_CASE("spacing curves: linear and the eases", "[warp][timing]") {
    CHECK(Spacing::linear()(0.3) == Approx(0.3));
    const Spacing in = *spacing_from_name("ease-in"), out = *spacing_from_name("ease-out"),
                  io = *spacing_from_name("ease-in-out");
    CHECK(in(0.5) == Approx(0.25));   // slow departure from the first key
    CHECK(out(0.5) == Approx(0.75));  // slow arrival at the second key
    CHECK(io(0.5) == Approx(0.5));
    CHECK(io(0.25) < 0.25);
    for (const Spacing& s : {in, out, io}) {
        CHECK(s(0) == 0);
        CHECK(s(1) == 1);
    }
    CHECK_FALSE(spacing_from_name("bouncy"));
}

TEST_CASE("monotone cubic spacing through knots stays monotone", "[warp][timing]") {
    const Spacing s = Spacing::curve({{0, 0}, {0.2, 0.5}, {0.3, 0.52}, {1, 1}});
    CHECK(s(0.2) == Approx(0.5));
    CHECK(s(0.3) == Approx(0.52));
    double prev = 0;
    for (int i = 1; i <= 1000; ++i) {
        const double v = s(i / 1000.0);
        CHECK(v >= prev - 1e-12);
        prev = v;
    }
    CHECK(check_spacing_knots({{0, 0}, {0.5, 0.4}, {0.4, 1}}, {}) != "");
    // Given slopes are honoured (Frite stores them): a straight line.
    const Spacing line = Spacing::curve({{0, 0}, {0.5, 0.5}, {1, 1}}, {1, 1, 1});
    CHECK(line(0.37) == Approx(0.37));
}
