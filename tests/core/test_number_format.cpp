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

TEST_CASE("appended fixed notation is format_fixed's text after what was there", "[io][number_format]") {
    std::string out = "d=\"M";
    for (double v : {12.3456, -0.0004, 2.0, -7.25, 100.0, 0.0005})
        append_fixed(out += ' ', v, 3);
    CHECK(out == "d=\"M 12.346 0 2 -7.25 100 0.001");
    for (double v : {-0.4, 0.5, 1e60, -3.0, 1.25})
        for (int decimals : {0, 1, 3, 6}) {
            std::string appended = "x";
            append_fixed(appended, v, decimals);
            CHECK(appended == "x" + format_fixed(v, decimals));
        }
    std::string unchanged = "kept";
    CHECK_THROWS_AS(append_fixed(unchanged, std::nan(""), 3), Error);
    CHECK(unchanged == "kept");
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
