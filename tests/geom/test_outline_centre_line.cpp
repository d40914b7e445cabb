#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "geom/outline_centre_line.h"
#include "io/svg_reader.h"
#include "support.h"

using namespace ib;

namespace {

// The outline Blender's Grease Pencil SVG export writes for a stroke (its
// perimeter: one side, a round cap, the other side back, a round cap) of
// half width `radius(s)` along `centre`.
template <class Radius>
std::vector<Vec2> brush_outline(const std::vector<Vec2>& centre, Radius radius) {
    const size_t n = centre.size();
    std::vector<Vec2> left, right;
    for (size_t i = 0; i < n; ++i) {
        const Vec2 t = glm::normalize(centre[std::min(i + 1, n - 1)] - centre[i > 0 ? i - 1 : 0]);
        const Vec2 normal(-t.y, t.x);
        const double r = radius(double(i) / double(n - 1));
        left.push_back(centre[i] + normal * r);
        right.push_back(centre[i] - normal * r);
    }
    auto cap = [&](size_t i, double from, std::vector<Vec2>& out) {
        const Vec2 t = glm::normalize(centre[std::min(i + 1, n - 1)] - centre[i > 0 ? i - 1 : 0]);
        const double base = std::atan2(t.y, t.x), r = radius(i == 0 ? 0.0 : 1.0);
        for (int k = 1; k < 8; ++k) {
            const double a = base + from - M_PI * k / 8;
            out.push_back(centre[i] + r * Vec2(std::cos(a), std::sin(a)));
        }
    };
    std::vector<Vec2> ring = left;
    cap(n - 1, M_PI / 2, ring);
    ring.insert(ring.end(), right.rbegin(), right.rend());
    cap(0, -M_PI / 2, ring);
    return ring;
}

std::vector<Vec2> arc_centre(int n) {
    return test::arc_stroke(0, {200, 300}, 150, -2.6, -0.5, n).points;
}

double distance_to(const std::vector<Vec2>& line, Vec2 p) {
    double best = 1e300;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 d = line[i + 1] - line[i];
        const double u = std::clamp(glm::dot(p - line[i], d) / glm::dot(d, d), 0.0, 1.0);
        best = std::min(best, glm::length(p - (line[i] + d * u)));
    }
    return best;
}

}  // namespace

TEST_CASE("a brush-stroke outline gives back its centre line and widths", "[geom][outline]") {
    const std::vector<Vec2> centre = arc_centre(60);
    // Width tapering from 6 px at the start to 12 px in the middle and back.
    const auto radius = [](double s) { return 3 + 3 * std::sin(M_PI * s); };
    CentreLine c;
    std::string why;
    REQUIRE(outline_centre_line(brush_outline(centre, radius), c, why));
    REQUIRE(c.points.size() >= 20);
    double worst = 0;
    for (const Vec2& p : c.points) worst = std::max(worst, distance_to(centre, p));
    CHECK(worst < 0.5);
    // Ends within a cap's radius of the stroke's ends (either way round), not at the cap tips.
    if (glm::length(c.points.front() - centre.front()) > glm::length(c.points.back() - centre.front()))
        std::reverse(c.points.begin(), c.points.end());
    CHECK(glm::length(c.points.front() - centre.front()) < 3.5);
    CHECK(glm::length(c.points.back() - centre.back()) < 3.5);
    // The width in the middle is the brush's 12 px.
    CHECK(c.widths[c.widths.size() / 2] == Approx(12).epsilon(0.08));
    // Length: the centre line covers the stroke.
    CHECK(arc_length(c.points) == Approx(arc_length(centre)).epsilon(0.05));
}

TEST_CASE("a filled region that is no brush stroke is refused", "[geom][outline]") {
    std::vector<Vec2> square{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
    CentreLine c;
    std::string why;
    CHECK_FALSE(outline_centre_line(square, c, why));
    CHECK_THAT(why, Catch::Contains("filled region"));
}

TEST_CASE("Grease Pencil SVG exports (filled outlines) read as centre lines", "[io][svg][outline]") {
    // Blender's exporter writes each stroke as <path fill="#RRGGBB"
    // stroke="none" fill-opacity d="Mx,yLx,y..."> (std::to_string numbers)
    // inside a <g> per layer; this file is made the same way.
    std::string svg = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Generator: Blender, SVG Export for Grease Pencil - v1.0 -->
<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">
<svg version="1.0" x="0px" y="0px" xmlns="http://www.w3.org/2000/svg" width="400px" height="400px" viewBox="0 0 400 400">
<g id="blender_frame_1"><g id="blender_object_Stroke"><!--Layer: Lines-->
<g id="Lines">
)";
    const std::vector<Vec2> centre = arc_centre(50);
    for (int k = 0; k < 2; ++k) {
        std::vector<Vec2> ring = brush_outline(centre, [](double) { return 2.5; });
        std::string d = "M";
        for (size_t i = 0; i < ring.size(); ++i) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%s%f,%f", i ? "L" : "", ring[i].x, ring[i].y + 40 * k);
            d += buf;
        }
        svg += "<path fill-opacity=\"1.000000\" fill=\"#1A1A1A\" stroke=\"none\" d=\"" + d + "\"/>\n";
    }
    svg += "</g>\n<g id=\"Shading\"><path fill=\"#000000\" stroke=\"none\" d=\"M10,10L40,10L40,14L10,14\"/></g>\n";
    svg += "</g></g>\n</svg>\n";
    Warnings w;
    const Drawing drawing = parse_drawing_svg(svg, "gp.svg", SvgReadOptions{}, w);
    // The frame and object groups around the layers are unwrapped: the layers are Blender's.
    REQUIRE(drawing.layers.size() == 2);
    CHECK(drawing.layers[0].name == "Lines");
    CHECK(drawing.layers[1].name == "Shading");
    REQUIRE(drawing.layers[1].strokes.size() == 1);
    CHECK(drawing.layers[1].strokes[0].width(2) == Approx(4).epsilon(0.05));
    REQUIRE(drawing.layers[0].strokes.size() == 2);
    for (const Stroke& s : drawing.layers[0].strokes) {
        CHECK(s.points.front() != s.points.back());  // a line, not a loop
        CHECK(s.width(s.size() / 2) == Approx(5).epsilon(0.1));
        CHECK(s.color == Color{0x1a, 0x1a, 0x1a, 255});
        CHECK(arc_length(s) == Approx(arc_length(centre)).epsilon(0.05));
    }
    // A filled square (a background) or a shape with a hole is skipped, with a warning saying how to export lines.
    const std::string head = R"(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">)";
    Warnings region;
    const Drawing sq = parse_drawing_svg(head + R"(<rect x="10" y="10" width="50" height="50" fill="red" stroke="none"/>)"
                                                R"(<path d="M0 0 H90 V90 H0 Z M30 30 H60 V60 H30 Z" stroke="none"/>)"
                                                R"(<path d="M5 95 L95 95" stroke="black"/></svg>)",
                                         "sq.svg", SvgReadOptions{}, region);
    REQUIRE(sq.layers.size() == 1);
    CHECK(sq.layers[0].strokes.size() == 1);  // the line only
    REQUIRE(region.list().size() == 2);
    CHECK_THAT(region.list()[0], Catch::StartsWith("sq.svg:1: <rect> not read: a filled outline") &&
                                     Catch::Contains("not a brush stroke") && Catch::Contains("export centre lines"));
    CHECK_THAT(region.list()[1], Catch::Contains("with a hole"));
}
