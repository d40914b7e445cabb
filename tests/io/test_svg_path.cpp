#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "io/svg_path.h"

using namespace ib;

namespace {
// Commands as a compact string "M0,0 L10,0 C... Z" for table-driven checks.
std::string kinds(const Parsed<std::vector<PathCommand>>& r) {
    std::string s;
    for (const auto& c : r.value()) s += "MLCZ"[c.kind];
    return s;
}
}  // namespace

TEST_CASE("path data: absolute and relative commands", "[io][svg]") {
    const auto r = parse_svg_path("M10 20 l5 0 h5 v-10 H0 V0 z");
    REQUIRE(r.ok());
    CHECK(kinds(r) == "MLLLLLZ");
    CHECK(r.value()[1].p == Vec2(15, 20));
    CHECK(r.value()[2].p == Vec2(20, 20));
    CHECK(r.value()[3].p == Vec2(20, 10));
    CHECK(r.value()[4].p == Vec2(0, 10));
    CHECK(r.value()[5].p == Vec2(0, 0));
    CHECK(r.value()[6].p == Vec2(10, 20));
}

TEST_CASE("path data: tricky number syntax", "[io][svg]") {
    struct Case {
        const char* data;
        const char* kinds;
        Vec2 last;
    };
    const Case cases[] = {
        {"M10-20L30-40", "ML", {30, -40}},
        {"M.5.5l.5.5", "ML", {1, 1}},
        {"M1e1,2E-1 L+3,4", "ML", {3, 4}},
        {"M 10 20 30 40", "ML", {30, 40}},          // implicit lineto after moveto
        {"m 10 20 30 40", "ML", {40, 60}},          // relative implicit lineto
        {"M 10 20 L 30 40 Z Z Z", "MLZZZ", {10, 20}},
        {"M0,0 C1,1 2,2 3,3 4,4 5,5 6,6", "MCC", {6, 6}},
    };
    for (const Case& c : cases) {
        INFO(c.data);
        const auto r = parse_svg_path(c.data);
        CHECK(r.ok());
        CHECK(kinds(r) == c.kinds);
        CHECK(r.value().back().p.x == Approx(c.last.x));
        CHECK(r.value().back().p.y == Approx(c.last.y));
    }
}

TEST_CASE("path data: S and T reflect only after C/S and Q/T", "[io][svg]") {
    auto r = parse_svg_path("M0 0 C0 10 10 10 10 0 S20 -10 20 0");
    REQUIRE(r.ok());
    CHECK(r.value()[2].c1 == Vec2(10, -10));  // reflection of (10, 10) about (10, 0)
    r = parse_svg_path("M0 0 L10 0 S20 -10 20 0");
    REQUIRE(r.ok());
    CHECK(r.value()[2].c1 == Vec2(10, 0));  // no reflection after L
    r = parse_svg_path("M0 0 Q5 10 10 0 T20 0");
    REQUIRE(r.ok());
    // T's control point is (15, -10); as a cubic, c1 = p0 + 2/3 (q - p0).
    CHECK(r.value()[2].c1.x == Approx(10 + 2.0 / 3 * 5));
    CHECK(r.value()[2].c1.y == Approx(-20.0 / 3));
}

TEST_CASE("path data: arcs with single-character flags", "[io][svg]") {
    const auto r = parse_svg_path("M10-20A5.5.3-4 010-.1");
    REQUIRE(r.ok());
    // rx 5.5, ry .3, angle -4, flags 0 and 1, then the end point (0, -.1).
    CHECK(r.value().back().p.x == Approx(0).margin(1e-12));
    CHECK(r.value().back().p.y == Approx(-0.1));
    // A half circle of radius 10 flattens to points at distance 10 from its centre.
    const auto half = parse_svg_path("M0 0 A10 10 0 0 1 20 0");
    REQUIRE(half.ok());
    const auto polys = flatten_path(half.value(), 0.01);
    REQUIRE(polys.size() == 1);
    for (const Vec2& p : polys[0]) CHECK(glm::distance(p, Vec2(10, 0)) == Approx(10).margin(0.02));
    CHECK(polys[0][polys[0].size() / 2].y == Approx(-10).margin(0.1));  // sweep-flag 1 goes through y < 0
    // Radii too small to reach the end point are scaled up, however small
    // (SVG F.6.6): 1e-300 draws the same half circle as 1 (it underflowed
    // to a point at infinity).
    for (const char* d : {"M0 0 A1e-300 1e-300 0 0 1 20 0", "M0 0 A1 1 0 0 1 20 0"}) {
        INFO(d);
        const auto tiny = parse_svg_path(d);
        REQUIRE(tiny.ok());
        const auto flat = flatten_path(tiny.value(), 0.01);
        REQUIRE(flat.size() == 1);
        for (const Vec2& p : flat[0]) CHECK(glm::distance(p, Vec2(10, 0)) == Approx(10).margin(0.02));
    }
}

TEST_CASE("path data: errors keep what came before and say where", "[io][svg]") {
    auto r = parse_svg_path("M10 10 L20 20 L30 x");
    CHECK_FALSE(r.ok());
    CHECK(kinds(r) == "ML");
    CHECK(r.error().offset == 18);
    r = parse_svg_path("L10 10");
    CHECK_FALSE(r.ok());
    CHECK(r.value().empty());
    r = parse_svg_path("M0 0 A10 10 0 2 1 20 0");  // flag must be 0 or 1
    CHECK_FALSE(r.ok());
    r = parse_svg_path("M0 0 A9e300 9e300 0 0 1 9e307 0");  // absurd magnitudes are errors, not infinities
    CHECK_FALSE(r.ok());
}

TEST_CASE("flattening: subpaths become separate polylines, curves within tolerance", "[io][svg]") {
    const auto r = parse_svg_path("M0 0 C0 100 100 100 100 0 M200 0 L300 0");
    REQUIRE(r.ok());
    const auto polys = flatten_path(r.value(), 0.1);
    REQUIRE(polys.size() == 2);
    CHECK(polys[0].size() > 10);
    CHECK(polys[0].back() == Vec2(100, 0));
    CHECK(polys[1].size() == 2);
    // The curve's midpoint (t = 1/2) is at (50, 75).
    double best = 1e9;
    for (const Vec2& p : polys[0]) best = std::min(best, glm::distance(p, Vec2(50, 75)));
    CHECK(best < 2.0);
}

TEST_CASE("random path data never crashes, hangs or yields non-finite points", "[io][svg][fuzz]") {
    const std::string alphabet = "MmLlHhVvCcSsQqTtAaZz0123456789.-+eE, \n";
    uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return size_t(state >> 33);
    };
    size_t parsed = 0;
    for (int n = 0; n < 3000; ++n) {
        std::string data;
        const size_t len = next() % 40;
        for (size_t i = 0; i < len; ++i) data += alphabet[next() % alphabet.size()];
        const auto r = parse_svg_path(data);
        parsed += r.ok();
        CHECK((r.ok() || r.error().offset <= data.size()));
        for (const auto& poly : flatten_path(r.value(), 0.1))
            for (const Vec2& p : poly) REQUIRE((std::isfinite(p.x) && std::isfinite(p.y)));
    }
    CHECK(parsed > 0);
}

TEST_CASE("flattening a huge cubic costs at most 1024 segments", "[io][svg]") {
    const Parsed<std::vector<PathCommand>> r = parse_svg_path("M0 0 C 1e7 0 0 1e7 1e7 1e7");
    REQUIRE(r.ok());
    const auto lines = flatten_path(r.value(), 0.1);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].size() <= 1025);
    CHECK(lines[0].size() > 256);  // still finely subdivided
}
