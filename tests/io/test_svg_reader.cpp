#include <catch2/catch.hpp>

#include "core/error.h"
#include "io/svg_reader.h"
#include "io/svg_writer.h"
#include "support.h"

using namespace ib;

namespace {
Drawing read(const std::string& text, Warnings* w = nullptr) {
    Warnings local;
    return parse_drawing_svg(text, "k.svg", SvgReadOptions{}, w ? *w : local);
}
std::string error_of(const std::string& text) {
    return test::input_error_of([&] { read(text); });
}
}  // namespace

TEST_CASE("top-level groups become layers, transforms and widths apply", "[io][svg]") {
    const Drawing d = read(R"SVG(<?xml version="1.0"?>
<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100">
  <path d="M0 0 L10 0" stroke="#ff0000"/>
  <g id="arm" transform="translate(100 0)" stroke-width="3">
    <g transform="scale(2)"><polyline points="0,0 5,0 5,5"/></g>
    <line x1="0" y1="10" x2="10" y2="10" style="stroke: blue; stroke-width: 1.5"/>
  </g>
  <g><path d="M0 0 L1 1 M5 5 L6 6"/></g>
</svg>)SVG");
    CHECK(d.width == 200);
    CHECK(d.height == 100);
    REQUIRE(d.layers.size() == 3);
    CHECK(d.layers[0].name.empty());  // loose shapes
    REQUIRE(d.layers[0].strokes.size() == 1);
    CHECK(d.layers[0].strokes[0].color == Color{255, 0, 0, 255});
    const Layer& arm = d.layers[1];
    CHECK(arm.name == "arm");
    REQUIRE(arm.strokes.size() == 2);
    CHECK(arm.strokes[0].points.back() == Vec2(110, 10));
    CHECK(arm.strokes[0].thickness == Approx(6));  // width 3 scaled by 2
    CHECK(arm.strokes[1].thickness == Approx(1.5));
    CHECK(arm.strokes[1].color == Color{0, 0, 255, 255});
    CHECK(d.layers[2].strokes.size() == 2);  // two subpaths, two strokes
}

TEST_CASE("viewBox maps to the canvas", "[io][svg]") {
    const Drawing d = read(R"SVG(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200" viewBox="0 0 100 100">
  <path d="M10 10 L20 10"/></svg>)SVG");
    REQUIRE(d.layers.size() == 1);
    CHECK(d.layers[0].strokes[0].points[0] == Vec2(20, 20));
    CHECK(d.layers[0].strokes[0].thickness == Approx(2));
}

TEST_CASE("basic shapes become closed strokes", "[io][svg]") {
    const Drawing d = read(R"SVG(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
  <rect x="10" y="10" width="20" height="10"/><circle cx="50" cy="50" r="10"/><polygon points="0 0 10 0 10 10"/>
  <ellipse cx="50" cy="50" rx="0" ry="3"/></svg>)SVG");
    REQUIRE(d.layers.size() == 1);
    const auto& s = d.layers[0].strokes;
    REQUIRE(s.size() == 3);  // zero-radius ellipse draws nothing
    CHECK(arc_length(s[0]) == Approx(60));
    CHECK(arc_length(s[1]) == Approx(2 * M_PI * 10).epsilon(0.01));
    CHECK(s[2].points.back() == s[2].points.front());
}

TEST_CASE("SVG errors name file and line", "[io][svg]") {
    CHECK_THAT(error_of("<svg width='10' height='10'>\n<path d='M0 0'>\n</svg>"), Catch::StartsWith("k.svg:2: malformed XML: mismatched element"));
    CHECK(error_of("<html/>") == "k.svg:1: root element is not <svg>");
    CHECK(error_of("<svg><path d='M0 0 L1 1'/></svg>") == "k.svg:1: <svg> has no usable width/height or viewBox");
}

TEST_CASE("unsupported elements are ignored with one warning each", "[io][svg]") {
    Warnings w;
    read(R"SVG(<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><text>a</text><text>b</text>
      <image/><defs><path d="M0 0 L1 1"/></defs></svg>)SVG", &w);
    REQUIRE(w.list().size() == 2);
    CHECK_THAT(w.list()[0], Catch::Contains("<text>"));
    CHECK_THAT(w.list()[1], Catch::Contains("<image>"));
}

TEST_CASE("a frame SVG this tool wrote reads back with its layer names", "[io][svg]") {
    Drawing d;
    d.width = 50;
    d.height = 40;
    d.layers.push_back({"arm", {}});
    Stroke s;
    s.points = {{1, 2}, {20, 30}};
    d.layers[0].strokes.push_back(s);
    d.layers.push_back({"", {s}});
    const Drawing back = read(drawing_to_svg(d, FrameInfo{}));
    REQUIRE(back.layers.size() == 2);
    CHECK(back.layers[0].name == "arm");
    CHECK(back.layers[1].name.empty());
}

TEST_CASE("hostile sizes are refused before they cost memory", "[io][svg]") {
    const std::string head = R"(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">)";
    CHECK_THAT(error_of(R"(<svg xmlns="http://www.w3.org/2000/svg" width="3e10" height="10"/>)"),
               Catch::Contains("canvas larger than 1e6 px"));
    CHECK_THAT(error_of(head + R"(<ellipse cx="5" cy="5" rx="8" ry="4e40"/></svg>)"), Catch::Contains("k.svg:1"));
    CHECK_THAT(error_of(head + R"(<circle cx="1e300" cy="5" r="8"/></svg>)"), Catch::Contains("beyond"));
    // A circle as large as coordinates allow is drawn with at most 4097 points.
    const Drawing d = read(head + R"(<circle cx="0" cy="0" r="9e6"/></svg>)");
    REQUIRE(d.layers.size() == 1);
    CHECK(d.layers[0].strokes[0].size() <= 4097);
}

TEST_CASE("lengths take CSS units and percentages of the viewport", "[io][svg]") {
    // Inkscape writes the canvas in mm over a viewBox in user units.
    const Drawing page = read(R"(<svg xmlns="http://www.w3.org/2000/svg" width="210mm" height="297mm" viewBox="0 0 210 297">)"
                              R"(<path d="M0 0 L210 0" stroke="black"/></svg>)");
    CHECK(page.width == Approx(210 * 96 / 25.4));
    CHECK(page.height == Approx(297 * 96 / 25.4));
    REQUIRE(page.layers.size() == 1);
    CHECK(page.layers[0].strokes[0].points.back().x == Approx(page.width));
    // Units on shapes: 1in = 96px, 2.54cm = 96px, 72pt = 96px, 1pc = 16px,
    // 1em = 16px; percentages of the viewBox width, height and diagonal.
    const std::string head = R"(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100">)";
    const Drawing d = read(head + R"(<line x1="0.5in" y1="2.54cm" x2="72pt" y2="1pc" stroke="black"/>)"
                                  R"(<line x1="50%" y1="50%" x2="2em" y2="0" stroke="black"/>)"
                                  R"(<circle cx="0" cy="0" r="10%" stroke="black"/></svg>)");
    REQUIRE(d.layers.size() == 1);
    REQUIRE(d.layers[0].strokes.size() == 3);
    const auto& a = d.layers[0].strokes[0].points;
    CHECK(a.front().x == Approx(48));
    CHECK(a.front().y == Approx(96));
    CHECK(a.back().x == Approx(96));
    CHECK(a.back().y == Approx(16));
    const auto& b = d.layers[0].strokes[1].points;
    CHECK(b.front().x == Approx(100));
    CHECK(b.front().y == Approx(50));
    CHECK(b.back().x == Approx(32));
    double radius = 0;
    for (const Vec2& p : d.layers[0].strokes[2].points) radius = std::max(radius, glm::length(p));
    CHECK(radius == Approx(0.1 * std::sqrt((200.0 * 200 + 100 * 100) / 2)).epsilon(1e-3));
    // An unknown unit (or NaN) counts as unset (SVG 2), with a warning naming the attribute.
    Warnings w;
    const Drawing unset = read(head + R"(<circle cx="5furlong" cy="nan" r="8"/></svg>)", &w);
    REQUIRE(unset.layers.size() == 1);
    double far = 0;
    for (const Vec2& p : unset.layers[0].strokes[0].points) far = std::max(far, glm::length(p));
    CHECK(far == Approx(8));  // centred at (0, 0)
    REQUIRE(w.list().size() == 2);
    CHECK_THAT(w.list()[0], Catch::Contains("k.svg:1: <circle> attribute cx=\"5furlong\" is not a length; ignored"));
}

TEST_CASE("font-relative lengths follow font-size; rem the root's", "[io][svg]") {
    const Drawing d = read(R"(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200" font-size="32">)"
                           R"(<g font-size="20"><line x1="1em" y1="2ex" x2="1rem" y2="1ch" stroke="black"/></g></svg>)");
    const auto& p = d.layers[0].strokes[0].points;
    CHECK(p.front() == Vec2(20, 20));
    CHECK(p.back() == Vec2(32, 10));
}

TEST_CASE("an invalid transform is ignored with a warning (SVG 2)", "[io][svg]") {
    Warnings w;
    const Drawing d = read("<svg width='10' height='10'>\n\n<path transform='translate(1' d='M0 0 L5 5'/></svg>", &w);
    CHECK(d.layers[0].strokes[0].points[0] == Vec2(0, 0));
    REQUIRE(w.list().size() == 1);
    CHECK(w.list()[0] == "k.svg:3: ignoring malformed transform \"translate(1\" (at byte 11: expected \")\")");
}

TEST_CASE("rect and ellipse radii: auto values and clamping (SVG 2)", "[io][svg]") {
    const std::string head = R"(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200">)";
    // ry missing takes rx; rx larger than half the width is clamped to it.
    const Drawing d = read(head + R"(<rect x="0" y="0" width="100" height="50" rx="80"/>)"
                                  R"(<ellipse cx="100" cy="100" ry="30"/><ellipse cx="0" cy="0" rx="-5" ry="20"/>)"
                                  R"(<rect width="10" height="10" rx="-3"/></svg>)");
    const auto& s = d.layers[0].strokes;
    REQUIRE(s.size() == 4);
    // Clamped to rx = 50, ry = 25: a stadium of perimeter 2*50*0 + ellipse(50, 25) = 242.2.
    CHECK(arc_length(s[0]) == Approx(242.2).epsilon(0.01));
    CHECK(arc_length(s[1]) == Approx(2 * M_PI * 30).epsilon(0.01));
    CHECK(arc_length(s[2]) == Approx(2 * M_PI * 20).epsilon(0.01));
    CHECK(arc_length(s[3]) == Approx(40));  // a negative radius is auto: square corners
    // Rounded corners lie on the quarter ellipse: the middle of the first corner.
    const Drawing r = read(head + R"(<rect x="10" y="10" width="100" height="60" rx="20" ry="10"/></svg>)");
    double nearest = 1e9;
    const Vec2 mid(90 + 20 * std::cos(-M_PI / 4), 20 + 10 * std::sin(-M_PI / 4));
    for (const Vec2& p : r.layers[0].strokes[0].points) nearest = std::min(nearest, glm::length(p - mid));
    CHECK(nearest < 1.5);
    CHECK(r.layers[0].strokes[0].points.front() == r.layers[0].strokes[0].points.back());
}

TEST_CASE("preserveAspectRatio places the viewBox", "[io][svg]") {
    auto first_point = [](const std::string& aspect) {
        const Drawing d = read(R"(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100" viewBox="0 0 10 10" )"
                               R"(preserveAspectRatio=")" + aspect + R"("><path d="M10 10 L0 0"/></svg>)");
        return d.layers[0].strokes[0].points.front();
    };
    CHECK(first_point("xMidYMid meet") == Vec2(150, 100));
    CHECK(first_point("xMinYMin meet") == Vec2(100, 100));
    CHECK(first_point("xMaxYMax") == Vec2(200, 100));
    CHECK(first_point("none") == Vec2(200, 100));
    CHECK(first_point("xMinYMin slice") == Vec2(200, 200));
    const Drawing stretched = read(R"(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100" viewBox="0 0 10 10" )"
                                   R"(preserveAspectRatio="none"><path d="M0 0 L10 10"/></svg>)");
    CHECK(stretched.layers[0].strokes[0].points.back() == Vec2(200, 100));
}

TEST_CASE("<use> draws what it refers to, with a depth and a size limit", "[io][svg]") {
    Warnings w;
    const Drawing d = read(R"(<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="100" height="100">)"
                           R"(<defs><path id="tick" d="M0 0 L10 0" stroke-width="3"/>)"
                           R"(<symbol id="pair"><use href="#tick"/><use href="#tick" y="5"/></symbol></defs>)"
                           R"X(<use xlink:href="#tick" x="20" y="30"/><use href="#pair" transform="translate(50 0)"/>)X"
                           R"(<use href="#nothing"/><g id="loop"><use href="#loop"/></g></svg>)", &w);
    REQUIRE(d.layers.size() == 2);  // loose shapes, and the group "loop"
    const auto& s = d.layers[0].strokes;
    REQUIRE(s.size() == 3);
    CHECK(s[0].points[0] == Vec2(20, 30));
    CHECK(s[0].thickness == 3);
    CHECK(s[1].points[0] == Vec2(50, 0));
    CHECK(s[2].points[0] == Vec2(50, 5));
    CHECK(w.list().size() == 2);  // #nothing, and the loop
    // Ten uses of ten uses of ... of a path: refused, not expanded.
    std::string bomb = R"(<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><defs><path id="l0" d="M0 0 L1 1"/>)";
    for (int level = 1; level <= 6; ++level) {
        bomb += "<g id=\"l" + std::to_string(level) + "\">";
        for (int k = 0; k < 10; ++k) bomb += "<use href=\"#l" + std::to_string(level - 1) + "\"/>";
        bomb += "</g>";
    }
    bomb += R"(</defs><use href="#l6"/></svg>)";
    CHECK_THAT(error_of(bomb), Catch::Contains("more than 100000 elements drawn through <use>"));
}

TEST_CASE("Inkscape layers and sublayers become layers with their labels", "[io][svg]") {
    const Drawing d = read(R"(<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="100" height="100">)"
                           R"(<g inkscape:groupmode="layer" inkscape:label="Body" id="layer1"><path d="M0 0 L5 0"/>)"
                           R"(<g inkscape:groupmode="layer" inkscape:label="Arm"><path d="M0 5 L5 5"/></g>)"
                           R"(<g id="plain"><path d="M0 9 L5 9"/></g></g></svg>)");
    REQUIRE(d.layers.size() == 2);
    CHECK(d.layers[0].name == "Body");
    CHECK(d.layers[0].strokes.size() == 2);  // a plain group stays in its layer
    CHECK(d.layers[1].name == "Body/Arm");
    CHECK(d.layers[1].strokes.size() == 1);
}

TEST_CASE("visibility and stroke none: hidden shapes are not read", "[io][svg]") {
    const Drawing d = read(R"(<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">)"
                           R"(<g visibility="hidden"><path d="M0 0 L5 0"/><path visibility="visible" d="M0 1 L5 1"/></g>)"
                           R"(<path d="M0 2 L5 2" stroke="none" fill="none"/></svg>)");
    REQUIRE(d.layers.size() == 1);
    REQUIRE(d.layers[0].strokes.size() == 1);
    CHECK(d.layers[0].strokes[0].points[0] == Vec2(0, 1));
}

TEST_CASE("malformed path data draws the path up to the error, with a warning", "[io][svg]") {
    Warnings w;
    const Drawing d = parse_drawing_svg(
        "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>\n<path d='M0 0 L5 5 L9 q' stroke='black'/></svg>",
        "k.svg", SvgReadOptions{}, w);
    REQUIRE(d.layers.size() == 1);
    REQUIRE(d.layers[0].strokes.size() == 1);
    CHECK(d.layers[0].strokes[0].points.front() == Vec2(0, 0));
    CHECK(d.layers[0].strokes[0].points.back() == Vec2(5, 5));
    REQUIRE(w.list().size() == 1);
    CHECK(w.list()[0] == "k.svg:2: malformed path data at byte 13: expected 2 numbers after lineto; drawn up to there");
}

TEST_CASE("data-visibility gives a shape's points their visibility thresholds", "[io][svg][visibility]") {
    const Drawing d = read(R"(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100">
<polyline points="20,50 60,50 100,50" stroke="black" fill="none" data-visibility="0 0.5 -0.25"/>
<line x1="0" y1="0" x2="10" y2="0" stroke="black"/></svg>)");
    REQUIRE(d.layers[0].strokes.size() == 2);
    CHECK(d.layers[0].strokes[0].visibility == std::vector<double>{0, 0.5, -0.25});
    CHECK(d.layers[0].strokes[1].visibility.empty());
    const std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="100">
<polyline points="20,50 60,50 100,50" stroke="black" fill="none" data-visibility="VALUES"/></svg>)";
    auto with = [&](const std::string& values) { return std::string(svg).replace(svg.find("VALUES"), 6, values); };
    CHECK(error_of(with("0 0.5")).find("one threshold per point (3 points") != std::string::npos);
    CHECK(error_of(with("0 0.5 3")).find("threshold 3 is outside [-2, 1]") != std::string::npos);
    CHECK(error_of(with("0 nan 0")).find("one threshold per point") != std::string::npos);
    CHECK(error_of(with("0 0 0")) == "no error");
}

TEST_CASE("a written frame's review reasons read from its root <svg>", "[io][svg][review]") {
    CHECK(svg_review_reasons("<svg data-frame=\"3\" data-review=\"1\" data-review-reasons=\"ghosting=14 px;tangle=5 "
                                "strokes\">\n<g/></svg>") == "ghosting=14 px;tangle=5 strokes");
    CHECK(svg_review_reasons("<svg data-frame=\"3\">\n<g data-review-reasons=\"x\"/></svg>").empty());
    CHECK(svg_review_reasons("").empty());
    CHECK(svg_review_reasons("not xml <").empty());
    CHECK(svg_review_reasons("<svg data-review-reasons=\"a&amp;b\"/>") == "a&b");
}
