#include <catch2/catch.hpp>

#include "io/svg_transform.h"

using namespace ib;

TEST_CASE("transform lists compose left to right", "[io][svg]") {
    const auto m = parse_svg_transform("translate(10, 20) scale(2)");
    REQUIRE(m);
    const Vec2 p = m->apply({1, 1});
    CHECK(p.x == Approx(12));
    CHECK(p.y == Approx(22));
    CHECK(m->mean_scale() == Approx(2));
}

TEST_CASE("rotate about a centre, skew and matrix", "[io][svg]") {
    const auto r = parse_svg_transform("rotate(90 10 10)");
    REQUIRE(r);
    const Vec2 p = r->apply({20, 10});
    CHECK(p.x == Approx(10));
    CHECK(p.y == Approx(20));
    const auto s = parse_svg_transform("skewX(45)");
    REQUIRE(s);
    CHECK(s->apply({0, 1}).x == Approx(1));
    const auto m = parse_svg_transform("matrix(1,0,0,1,5,6)");
    REQUIRE(m);
    CHECK(m->apply({0, 0}) == Vec2(5, 6));
}

TEST_CASE("malformed transforms are rejected with an offset", "[io][svg]") {
    struct Bad {
        const char* text;
        size_t offset;
        const char* says;
    };
    for (const Bad& b : {Bad{"translate(10", 12, ")"}, Bad{"rotate(1 2)", 0, "wrong number of arguments"},
                         Bad{"spin(3)", 0, "unknown transform"}, Bad{"scale(2) x", 9, "expected a transform"},
                         Bad{"matrix(1 2 3 4 5 6 7)", 19, "more than 6"}, Bad{"scale(1e999)", 6, "finite number"}}) {
        const Parsed<Affine> m = parse_svg_transform(b.text);
        INFO(b.text);
        REQUIRE_FALSE(m);
        CHECK(m.error().offset == b.offset);
        CHECK(m.error().message.find(b.says) != std::string::npos);
    }
}
