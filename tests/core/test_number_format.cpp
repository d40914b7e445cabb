#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/number_format.h"

using namespace ib;

TEST_CASE("fixed notation of huge numbers is exact, never uninitialized bytes", "[io][number_format]") {
    // The double nearest 1e60 has 60 digits: with 6 decimals more than the
    // old 64-byte buffer held, which then went out as uninitialized bytes.
    const std::string s = format_fixed(1e60, 6);
    char exact[128];
    std::snprintf(exact, sizeof exact, "%.0f", 1e60);
    CHECK(s == exact);
    CHECK(format_fixed(1e60, 6) == s);  // same bytes every time
    CHECK(format_fixed(-std::numeric_limits<double>::max(), 3).size() == 310);
    CHECK(format_fixed(1.5, 3) == "1.5");
    CHECK(format_fixed(-0.0001, 3) == "0");
}

TEST_CASE("a non-finite number reaching a writer is reported as a bug", "[io][number_format]") {
    for (double v : {std::nan(""), std::numeric_limits<double>::infinity()}) {
        CHECK_THROWS_AS(format_fixed(v, 3), Error);
        CHECK_THROWS_AS(format_shortest(v), Error);
        try {
            format_fixed(v, 3);
        } catch (const Error& e) {
            CHECK(e.kind() == ErrorKind::Internal);
        }
    }
}
