#include <catch2/catch.hpp>

#include "io/color_parse.h"
#include "core/number_format.h"

using namespace ib;

TEST_CASE("colours: hex forms, rgb(), keywords; anything else is not a colour", "[io][color]") {
    CHECK(parse_color("#000000") == Color{0, 0, 0, 255});
    CHECK(parse_color("#FF8000") == Color{255, 128, 0, 255});
    CHECK(parse_color("#f80") == Color{255, 136, 0, 255});
    CHECK(parse_color("#11223344") == Color{0x11, 0x22, 0x33, 0x44});
    CHECK(parse_color("rgb(10, 20, 30)") == Color{10, 20, 30, 255});
    CHECK(parse_color("rgb(100%, 0%, 50%)") == Color{255, 0, 128, 255});
    CHECK(parse_color("red") == Color{255, 0, 0, 255});
    CHECK(parse_color("blue") == Color{0, 0, 255, 255});
    for (const char* bad : {"", "#", "#12", "#12345", "#gggggg", "rgb(1, 2)", "none", "url(#g)", "currentColor", "bleu"})
        CHECK_FALSE(parse_color(bad));
}

TEST_CASE("colours are written as they read back", "[io][color]") {
    for (const Color c : {Color{0, 0, 0, 255}, Color{18, 52, 86, 255}, Color{255, 255, 255, 0}, Color{1, 2, 3, 128}}) {
        INFO(format_color(c));
        CHECK(parse_color(format_color(c)) == c);
    }
}
