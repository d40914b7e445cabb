#include <catch2/catch.hpp>

#include "io/drawing_outline.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/drawing_file.h"
#include "io/drawing_json.h"
#include "io/text_file.h"
#include "support.h"

using namespace ib;
namespace fs = std::filesystem;

namespace {

std::string error_of(const std::string& path, Drawing (*read)(const std::string&, Warnings&)) {
    Warnings w;
    try {
        read(path, w);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("a drawing's outline is its canvas and layer names, without strokes", "[io][outline]") {
    size_t drawings = 0;
    for (const auto& sample : fs::directory_iterator(test::source_path("samples"))) {
        if (!sample.is_directory()) continue;
        for (const auto& file : fs::directory_iterator(sample.path())) {
            const std::string ext = file.path().extension().string();
            const std::string path = file.path().string();
            if (ext != ".svg" && !(ext == ".json" && json_declares_format(read_text_file(path), "inbetween-drawing")))
                continue;
            INFO(path);
            Warnings w;
            const Drawing full = read_drawing_file(path, w);
            const Drawing outline = read_drawing_outline(path, w);
            CHECK(outline.width == full.width);
            CHECK(outline.height == full.height);
            REQUIRE(outline.layers.size() == full.layers.size());
            for (size_t l = 0; l < full.layers.size(); ++l) {
                CHECK(outline.layers[l].name == full.layers[l].name);
                CHECK(outline.layers[l].strokes.empty());
            }
            ++drawings;
        }
    }
    CHECK(drawings >= 10);
}

TEST_CASE("an outline passes over the strokes, and a malformed outline is the full reader's error", "[io][outline]") {
    const fs::path dir = test::temp_folder("outline");
    const std::string bad_strokes = (dir / "bad_strokes.json").string();
    std::ofstream(bad_strokes) << R"({"format": "inbetween-drawing", "version": 1,
        "canvas": {"width": 640, "height": 480},
        "layers": [{"name": "ink", "strokes": [{"points": "not points"}]}, {"name": "paint \"2\"", "strokes": []}]})";
    Warnings w;
    const Drawing d = read_drawing_outline(bad_strokes, w);
    CHECK(d.width == 640);
    CHECK(d.height == 480);
    REQUIRE(d.layers.size() == 2);
    CHECK(d.layers[1].name == "paint \"2\"");
    CHECK_THROWS_AS(read_drawing_file(bad_strokes, w), Error);  // what the jobs that draw it say

    const std::string truncated = (dir / "truncated.json").string();
    std::ofstream(truncated) << R"({"format": "inbetween-drawing", "version": 1, "canvas": {"width": 640,)";
    const std::string tiny = (dir / "tiny.json").string();
    std::ofstream(tiny) << R"({"format": "inbetween-drawing", "version": 1, "canvas": {"width": 0, "height": 480}, "layers": []})";
    for (const std::string& path : {truncated, tiny, (dir / "missing.json").string()}) {
        INFO(path);
        CHECK(error_of(path, read_drawing_outline) == error_of(path, read_drawing_file));
        CHECK(error_of(path, read_drawing_outline) != "no error");
    }
}
