#include <catch2/catch.hpp>

#include "io/svg_length.h"

using namespace ib;

TEST_CASE("SVG lengths resolve absolute and relative units to px", "[io][svg]") {
    LengthContext c;
    c.percent_of = 200;
    c.font_size = 10;
    c.root_font_size = 20;
    CHECK(*parse_svg_length("12", c) == 12);
    CHECK(*parse_svg_length("12px", c) == 12);
    CHECK(*parse_svg_length("1in", c) == Approx(96));
    CHECK(*parse_svg_length("2.54cm", c) == Approx(96));
    CHECK(*parse_svg_length("72pt", c) == Approx(96));
    CHECK(*parse_svg_length("50%", c) == Approx(100));
    CHECK(*parse_svg_length("2em", c) == Approx(20));
    CHECK(*parse_svg_length("1rem", c) == Approx(20));
    for (const char* bad : {"", "12furlongs", "1e999", "12px junk", "px"}) {
        INFO(bad);
        CHECK_FALSE(parse_svg_length(bad, c));
    }
    c.percent_of = 0;
    CHECK_FALSE(parse_svg_length("50%", c));
    // Where and what: the unit after the number, or the number itself.
    const Parsed<double> unit = parse_svg_length(" 12furlongs", c);
    REQUIRE_FALSE(unit);
    CHECK(unit.error().offset == 3);
    CHECK(unit.error().message.find("furlongs") != std::string::npos);
    CHECK(parse_svg_length("  px", c).error().offset == 2);
}

TEST_CASE("number lists split on white space and commas and stop at an error", "[io][svg]") {
    CHECK(parse_number_list("1,2 -3e1\t.5") == std::vector<double>{1, 2, -30, 0.5});
    const Parsed<std::vector<double>> bad = parse_number_list("4 5 x 6");
    REQUIRE_FALSE(bad);
    CHECK(bad.value() == std::vector<double>{4, 5});  // the numbers before the error
    CHECK(bad.error().offset == 4);
}
