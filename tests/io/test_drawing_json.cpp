#include <catch2/catch.hpp>

#include "core/error.h"
#include "io/drawing_json.h"
#include "support.h"

using namespace ib;

namespace {
std::string error_of(const std::string& text) {
    return test::input_error_of([&] { parse_drawing_json(text, "d.json"); });
}
const char* kHeader = R"("format": "inbetween-drawing", "version": 1, "canvas": {"width": 100, "height": 50})";
}  // namespace

TEST_CASE("a drawing round-trips through JSON exactly", "[io][json]") {
    Drawing d;
    d.width = 640;
    d.height = 480;
    Layer l;
    l.name = "body \"main\"";
    Stroke s = test::arc_stroke(7, {100.125, 200}, 33.3, 0.1, 2.9, 17, 2.75);
    s.pressure[3] = 0.123456789;
    s.color = {10, 20, 30, 200};
    s.from = {1, 7, 4};
    l.strokes.push_back(s);
    l.strokes.push_back(test::line_stroke(9, {0, 0}, {1e-7, 3}, 2));
    d.layers.push_back(l);
    d.layers.push_back(Layer{"empty", {}});
    FrameInfo info;
    info.frame = 12;
    info.layers = {{0.25, false}, {0.25, false}};
    const std::string text = drawing_to_json(d, &info);
    const Drawing back = parse_drawing_json(text, "rt.json");
    REQUIRE(back.layers.size() == 2);
    CHECK(back.width == 640);
    CHECK(back.layers[0].name == l.name);
    REQUIRE(back.layers[0].strokes.size() == 2);
    const Stroke& b = back.layers[0].strokes[0];
    CHECK(b.id == 7);
    CHECK(b.points == s.points);
    CHECK(b.pressure == s.pressure);
    CHECK(b.thickness == s.thickness);
    CHECK(b.color == s.color);
    CHECK(b.from.key == 1);
    CHECK(b.from.candidate == 4);
    CHECK(back.layers[0].strokes[1].from.key == -1);
    CHECK(back.layers[1].strokes.empty());
    // Writing again gives the same bytes.
    CHECK(drawing_to_json(back, &info) == text);
}

TEST_CASE("a coordinate that overflows to infinity is an error at its line and column", "[io][json][fp-unsafe]") {
    CHECK_THAT(error_of(std::string("{") + kHeader + R"(, "layers": [{"strokes": [{"points": [[1, 1e400]]}]}]})"),
               Catch::StartsWith("d.json:1:") && Catch::EndsWith("number out of range: 1e400"));
}

TEST_CASE("drawing JSON errors name the pointer", "[io][json]") {
    CHECK(error_of(std::string("{") + kHeader + R"(, "layers": [{"strokes": [{"points": []}]}]})") ==
          "d.json:/layers/0/strokes/0/points: stroke has no points");
    CHECK(error_of(std::string("{") + kHeader + R"(, "layers": [{"strokes": [{"points": [[1, 2], [3]]}]}]})") ==
          "d.json:/layers/0/strokes/0/points/1: expected a point [x, y]");
    CHECK(error_of(std::string("{") + kHeader + R"(, "layers": [{"strokes": [{"points": [[1, 2]], "colour": "#000"}]}]})") ==
          "d.json:/layers/0/strokes/0/colour: unknown key \"colour\"");
    CHECK(error_of(std::string("{") + kHeader + R"(, "layers": [{"strokes": [{"points": [[1, 2]], "pressure": [1, 2]}]}]})") ==
          "d.json:/layers/0/strokes/0/pressure: pressure has 2 values for 1 points");
    CHECK(error_of(std::string("{") + kHeader + R"(, "layers": [{"strokes": [{"id": 1, "points": [[1, 2]]}, {"id": 1, "points": [[1, 2]]}]}]})") ==
          "d.json:/layers/0/strokes/1: duplicate stroke id 1");
    CHECK(error_of(R"({"format": "inbetween-drawing", "version": 9, "canvas": {"width": 1, "height": 1}, "layers": []})") ==
          "d.json:/version: unsupported version 9 (this build reads up to 1)");
    CHECK(error_of(R"({"format": "svg", "version": 1})") ==
          "d.json:/format: expected format \"inbetween-drawing\", found \"svg\"");
    CHECK_THAT(error_of("{\"format\": "), Catch::StartsWith("d.json:1:12: malformed JSON"));
}
