#include <catch2/catch.hpp>

#include "core/error.h"
#include "io/drawing_file.h"
#include "io/scap.h"
#include "io/text_file.h"
#include "support.h"

using namespace ib;

namespace {
Drawing read(const std::string& text) {
    Warnings w;
    return parse_drawing_scap(text, "dir/sketch.scap", w);
}
std::string error_of(const std::string& text) {
    return test::input_error_of([&] { read(text); });
}
}  // namespace

TEST_CASE(".scap: canvas, thickness per file and per stroke, pressure", "[io][scap]") {
    const Drawing d = read("#300\t200\n@2\n{\n\t#7\t0\n\t1 2 0.5\n\t3 4 1\n}\n\n{\n\t#3 1\n\t@5\n\t10 10 0\n\t20 10 0\n}\n"
                           "#11 [0, 16) --> #173\n");
    CHECK(d.width == 300);
    CHECK(d.height == 200);
    REQUIRE(d.layers.size() == 1);
    CHECK(d.layers[0].name == "sketch");
    REQUIRE(d.layers[0].strokes.size() == 2);
    const Stroke& a = d.layers[0].strokes[0];
    CHECK(a.id == 0);
    CHECK(a.thickness == 2);
    CHECK(a.points[1] == Vec2(3, 4));
    CHECK(a.pressure == std::vector<double>{0.5, 1});
    CHECK(d.layers[0].strokes[1].thickness == 5);
    CHECK(d.layers[0].strokes[1].id == 1);
}

TEST_CASE(".scap: a file with pressure 0 everywhere draws at full width", "[io][scap]") {
    const Drawing d = read("#10 10\n{\n#0 0\n1 1 0\n2 2 0\n}\n");
    CHECK(d.layers[0].strokes[0].pressure == std::vector<double>{1, 1});
}

TEST_CASE(".scap: malformed files name the line", "[io][scap]") {
    CHECK_THAT(error_of(""), Catch::Contains("sketch.scap: empty file"));
    CHECK_THAT(error_of("300 200\n"), Catch::Contains(":1:") && Catch::Contains("#width height"));
    CHECK_THAT(error_of("#300 0\n"), Catch::Contains(":1:"));
    CHECK_THAT(error_of("#30 20\n{\n1 2\n}\n"), Catch::Contains(":3:") && Catch::Contains("x y pressure"));
    CHECK_THAT(error_of("#30 20\n{\n1 2 nan\n}\n"), Catch::Contains(":3:"));
    CHECK_THAT(error_of("#30 20\n{\n1 2 0.5\n"), Catch::Contains(":2:") && Catch::Contains("not closed"));
    CHECK_THAT(error_of("#30 20\n{\n1e9 2 0.5\n}\n"), Catch::Contains("1e7"));
    CHECK_THAT(error_of("#30 20\nhello\n"), Catch::Contains(":2:"));
}

TEST_CASE(".scap: written and read back gives the same strokes", "[io][scap]") {
    Drawing d;
    d.width = 64;
    d.height = 32;
    d.layers.resize(2);
    d.layers[0].strokes.push_back(test::line_stroke(4, {1, 2}, {30, 2}, 5, 3.0));
    d.layers[1].strokes.push_back(test::arc_stroke(9, {20, 16}, 8, 0, 2, 9, 1.5));
    d.layers[1].strokes[0].pressure[3] = 0.25;
    const Drawing back = read(drawing_to_scap(d));
    REQUIRE(back.layers[0].strokes.size() == 2);
    for (size_t i = 0; i < 2; ++i) {
        const Stroke& s = d.layers[i].strokes[0];
        const Stroke& r = back.layers[0].strokes[i];
        REQUIRE(r.size() == s.size());
        for (size_t k = 0; k < s.size(); ++k) {
            CHECK(std::fabs(r.points[k].x - s.points[k].x) <= 5e-4);
            CHECK(std::fabs(r.points[k].y - s.points[k].y) <= 5e-4);
            CHECK(r.width(k) == Approx(s.width(k)).margin(1e-3));
        }
    }
}

TEST_CASE("Every .scap sketch in ../shared/data/scap reads, with its strokes", "[io][scap][shared]") {
    const auto files = test::shared_files("scap", ".scap");
    if (files.empty()) {
        test::skip("../shared/data/scap is absent");
        return;
    }
    std::string counts;
    for (const std::string& f : files) {
        INFO(f);
        const std::string text = read_text_file(f);
        size_t blocks = 0;  // lines that open a stroke block
        for (size_t p = 0; (p = text.find('{', p)) != std::string::npos; ++p) ++blocks;
        Warnings w;
        const Drawing d = read_drawing_file(f, w);
        REQUIRE(d.layers.size() == 1);
        CHECK(d.layers[0].strokes.size() == blocks);
        CHECK(d.width > 0);
        for (const Stroke& s : d.layers[0].strokes) CHECK(arc_length(s) > 0);
        counts += " " + d.layers[0].name + " " + std::to_string(d.layers[0].strokes.size());
    }
    WARN(files.size() << " sketches read, strokes each:" << counts);
}
