// The GL stroke renderer and PNG output (built only with the GL backend).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/outputs.h"
#include "app/scene_file.h"
#include "app/sequence.h"
#include "gl/context.h"
#include "io/svg_writer.h"
#include "render/image_codec.h"
#include "render/stroke_renderer.h"
#include "support.h"

using namespace ib;
namespace fs = std::filesystem;

namespace {

bool inked(const Image& img, int x, int y) {
    const uint8_t* p = img.pixel(x, y);
    // Over white: dark enough to read as ink.
    const double a = p[3] / 255.0;
    const double lum = (1 - a) * 255 + a * (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]);
    return lum < 160;
}

double inked_iou(const Image& a, const Image& b) {
    size_t inter = 0, uni = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const bool ia = inked(a, x, y), ib = inked(b, x, y);
            inter += ia && ib;
            uni += ia || ib;
        }
    return uni ? double(inter) / double(uni) : 1.0;
}

bool have_rsvg() { return std::system("rsvg-convert --version >/dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("rendered strokes: width, caps and colour", "[render][gl]") {
    auto ctx = gl::create_context(gl::ContextKind::Auto);
    StrokeRenderer r(*ctx);
    Drawing d;
    d.width = 100;
    d.height = 60;
    Stroke s = test::line_stroke(0, {20, 30.5}, {80, 30.5}, 7, 10.0);
    s.color = {255, 0, 0, 255};
    d.layers.push_back(Layer{"", {s}});
    const Image img = r.render(d, RenderOptions{});
    REQUIRE(img.width == 100);
    REQUIRE(img.height == 60);
    // Inside the stroke: red; 10 px wide: ink from y 25.5 to 35.5; round caps reach x 15.
    CHECK(int(img.pixel(50, 30)[0]) == 255);
    CHECK(int(img.pixel(50, 30)[1]) == 0);
    CHECK(int(img.pixel(50, 27)[1]) == 0);
    CHECK(int(img.pixel(50, 22)[1]) == 255);  // white outside
    CHECK(int(img.pixel(16, 30)[1]) < 128);   // the cap
    CHECK(int(img.pixel(12, 30)[1]) == 255);
    // Anti-aliased edge: a partial value at y = 35 (the edge crosses the pixel centre region).
    const int edge = img.pixel(50, 35)[1];
    CHECK(edge > 0);
    CHECK(edge < 255);
    // Scale 2 doubles the image and the width.
    RenderOptions twice;
    twice.scale = 2;
    const Image big = r.render(d, twice);
    CHECK(big.width == 200);
    CHECK(int(big.pixel(100, 52)[1]) == 0);
    CHECK(int(big.pixel(100, 69)[1]) == 0);
    CHECK(int(big.pixel(100, 48)[1]) == 255);
    // Transparent background: untouched pixels have alpha 0.
    RenderOptions clear;
    clear.background = Color{255, 255, 255, 0};
    CHECK(int(r.render(d, clear).pixel(5, 5)[3]) == 0);
}

TEST_CASE("PNG encoding round-trips and is deterministic", "[render][gl]") {
    Image img(4, 3, 10, 20, 30, 255);
    img.pixel(1, 2)[0] = 200;
    const ImageCodec codec;
    const std::string a = codec.encode_png(img, "a.png"), b = codec.encode_png(img, "b.png");
    CHECK(a == b);
    CHECK(a.substr(1, 3) == "PNG");
    const fs::path file = test::temp_folder("png_roundtrip") / "a.png";
    std::ofstream(file, std::ios::binary) << a;
    const Image back = codec.read_image(file.string());
    fs::remove(file);
    CHECK(back.width == 4);
    CHECK(back.rgba == img.rgba);
}

TEST_CASE("a frame's PNG and its SVG agree (inked IoU >= 0.9 against rsvg-convert)", "[render][gl][samples]") {
    if (!have_rsvg()) {
        test::skip("rsvg-convert is not installed");
        return;
    }
    auto ctx = gl::create_context(gl::ContextKind::Auto);
    StrokeRenderer r(*ctx);
    const ImageCodec codec;
    const fs::path tmp = test::temp_folder("iou");
    double worst = 1;
    size_t frames = 0;
    for (const char* name : {"01_style", "03_thickness", "04_moving", "05_multi_layer", "06_table2"}) {
        Warnings w;
        const Scene scene = load_scene_file(test::source_path(std::string("samples/") + name + "/scene.json"), w);
        RunRequest o;
        o.threads = 2;
        const SequenceResult res = run_sequence(scene, o);
        for (const OutputFrame& f : res.frames) {
            const Image ours = r.render(f.drawing, RenderOptions{});
            const fs::path svg = tmp / "f.svg", png = tmp / "f.png";
            std::ofstream(svg) << drawing_to_svg(f.drawing, f.info);
            const std::string cmd = "rsvg-convert -b white -o '" + png.string() + "' '" + svg.string() + "'";
            REQUIRE(std::system(cmd.c_str()) == 0);
            const Image theirs = codec.read_image(png.string());
            REQUIRE(theirs.width == ours.width);
            const double iou = inked_iou(ours, theirs);
            INFO(name << " frame " << f.info.frame << " IoU " << iou);
            CHECK(iou >= 0.9);
            worst = std::min(worst, iou);
            ++frames;
        }
    }
    std::printf("PNG vs rsvg-convert(SVG): %zu frames, worst inked IoU %.3f\n", frames, worst);
    fs::remove_all(tmp);
}
