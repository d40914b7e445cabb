// Every bundled sample scene, run as the CLI runs it, meets the bounds its
// README promises: on every inbetween, total length within half a stroke of
// L* (the balanced budget; one stroke with batched selection, which keeps the
// paper's rule) and E_d < 0.05.
#include <catch2/catch.hpp>

#include <filesystem>

#include "app/sequence.h"
#include "app/scene_file.h"
#include "io/drawing_file.h"
#include "io/drawing_json.h"
#include "io/text_file.h"
#include "io/svg_reader.h"
#include "io/svg_writer.h"
#include "metrics/density_error.h"
#include "support.h"

using namespace ib;
namespace fs = std::filesystem;

TEST_CASE("bundled samples meet their bounds on every inbetween", "[app][samples]") {
    std::vector<fs::path> scenes;
    for (const auto& e : fs::directory_iterator(test::source_path("samples")))
        if (fs::is_regular_file(e.path() / "scene.json")) scenes.push_back(e.path() / "scene.json");
    std::sort(scenes.begin(), scenes.end());
    REQUIRE(scenes.size() >= 4);
    for (const fs::path& p : scenes)
    for (const Selection selection : {Selection::Exact, Selection::Batched}) {
        Warnings w;
        Scene scene = load_scene_file(p.string(), w);
        scene.params.selection = selection;
        CHECK(w.list().empty());  // registered samples: no "no lattice" warning
        RunRequest o;
        o.threads = 2;
        const SequenceResult r = run_sequence(scene, o);
        size_t checked = 0;
        double worst = 0;
        for (const OutputFrame& f : r.frames)
            for (const LayerFrame& lf : f.layers) {
                if (lf.state != LayerState::Inbetween) continue;
                const FrameSynthesis& s = lf.synthesis;
                INFO(p.string() << (selection == Selection::Batched ? " batched" : " exact") << " frame " << f.info.frame);
                const double L = total_length(s.strokes);
                const double slack = selection == Selection::Exact ? 0.5 : 1.0;
                CHECK(std::fabs(L - s.L_star) <= slack * s.max_candidate_length);
                const double E_d = density_error(s.target_integral, s.strokes, r.grid, scene.params.density);
                CHECK(E_d < 0.05);
                worst = std::max(worst, E_d);
                ++checked;
            }
        INFO(p.string());
        CHECK(checked >= 24);
        std::printf("%-28s %-8s inbetweens %3zu  max E_d %.4f\n", p.parent_path().filename().c_str(),
                    selection == Selection::Batched ? "batched" : "exact", checked, worst);
    }
}

namespace {

// Same strokes: layer by layer, stroke by stroke, the same points (to the
// 3 decimals frames are written with), widths and colours.
void require_same_strokes(const Drawing& a, const Drawing& b) {
    REQUIRE(a.layers.size() == b.layers.size());
    for (size_t l = 0; l < a.layers.size(); ++l) {
        const auto& sa = a.layers[l].strokes;
        const auto& sb = b.layers[l].strokes;
        CHECK(a.layers[l].name == b.layers[l].name);
        REQUIRE(sa.size() == sb.size());
        for (size_t i = 0; i < sa.size(); ++i) {
            REQUIRE(sa[i].size() == sb[i].size());
            CHECK(sa[i].color == sb[i].color);
            for (size_t k = 0; k < sa[i].size(); ++k) {
                REQUIRE(std::fabs(sa[i].points[k].x - sb[i].points[k].x) <= 5e-4);
                REQUIRE(std::fabs(sa[i].points[k].y - sb[i].points[k].y) <= 5e-4);
                REQUIRE(std::fabs(sa[i].width(k) - sb[i].width(k)) <= 5e-4 + 1e-9 * sa[i].width(k));
            }
        }
    }
}

}  // namespace

TEST_CASE("SVG round trip on every sample: keys as SVG, and every frame read back as a key, give the same strokes",
          "[app][samples][svg]") {
    for (const auto& e : fs::directory_iterator(test::source_path("samples"))) {
        const fs::path p = e.path() / "scene.json";
        if (!fs::is_regular_file(p)) continue;
        INFO(p.string());
        Warnings w;
        size_t keys = 0;
        for (const auto& k : fs::directory_iterator(e.path())) {  // the key drawings, written as SVG and read back
            if (k.path().extension() != ".json" || !json_declares_format(read_text_file(k.path().string()), "inbetween-drawing"))
                continue;
            const Drawing key = read_drawing_file(k.path().string(), w);
            require_same_strokes(key, parse_drawing_svg(drawing_file_text(key, DrawingFormat::Svg), "key.svg", {}, w));
            ++keys;
        }
        CHECK(keys >= 2);
        const Scene scene = load_scene_file(p.string(), w);
        RunRequest o;
        o.threads = 2;
        const SequenceResult r = run_sequence(scene, o);
        size_t strokes = 0;
        for (const OutputFrame& f : r.frames) {
            INFO("frame " << f.info.frame);
            const Drawing back = parse_drawing_svg(drawing_to_svg(f.drawing, f.info), "frame.svg", {}, w);
            require_same_strokes(f.drawing, back);
            for (const Layer& l : back.layers) strokes += l.strokes.size();
        }
        CHECK(strokes > 0);
    }
}
