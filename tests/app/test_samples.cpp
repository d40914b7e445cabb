// Every bundled sample scene, run as the CLI runs it, meets the bounds its
// README promises: on every inbetween, total length within half a stroke of
// L* (the balanced budget; one stroke with batched selection, which keeps the
// paper's rule) and E_d < 0.05.
#include <catch2/catch.hpp>

#include <filesystem>

#include "app/sequence.h"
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
        RunOptions o;
        o.threads = 2;
        const SequenceResult r = run_sequence(scene, o, w);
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
