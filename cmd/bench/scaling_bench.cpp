#include "scaling_bench.h"

#include <cstdio>

#include "core/error.h"
#include "core/rng.h"
#include "workload.h"

namespace bench {

namespace {

// Inbetweens synthesized per workload: the first of the interval's 46
// (enough for medians; the 10,000-stroke workload takes seconds per frame).
constexpr size_t kFrames = 12;

// Both tables run on the identity warp (keys as drawn, no lattice): the
// lattice's warping cost grows with points as the identity's does.
ib::Scene unregistered(ib::Scene scene) {
    for (ib::LayerTrack& t : scene.layers)
        for (ib::IntervalSpec& iv : t.intervals) iv.lattice.reset();
    return scene;
}

// Sample 06's scene with every point scaled by `s` about the origin (the
// canvas with it; pen widths as drawn).
ib::Scene scaled(const ib::Scene& base, double s) {
    ib::Scene scene = unregistered(base);
    scene.width *= s;
    scene.height *= s;
    for (ib::LayerTrack& t : scene.layers)
        for (ib::LayerKey& k : t.keys)
            for (ib::Stroke& st : k.strokes)
                for (ib::Vec2& p : st.points) p *= s;
    return scene;
}

// Sample 06's scene with each key's strokes drawn `copies` times, copy c
// offset by a few px (a deterministic jitter): more strokes over the same
// drawing, as a denser rough sketch has.
ib::Scene replicated(const ib::Scene& base, int copies) {
    ib::Scene scene = unregistered(base);
    for (ib::LayerTrack& t : scene.layers)
        for (ib::LayerKey& k : t.keys) {
            std::vector<ib::Stroke> all;
            for (int c = 0; c < copies; ++c) {
                ib::Rng rng(ib::hash_key({0x7265u /* "re" */, uint64_t(c)}));
                const ib::Vec2 offset = c == 0 ? ib::Vec2(0, 0) : ib::Vec2(rng.uniform(-4, 4), rng.uniform(-4, 4));
                for (ib::Stroke st : k.strokes) {
                    for (ib::Vec2& p : st.points) p += offset;
                    st.id = int(all.size());
                    all.push_back(std::move(st));
                }
            }
            k.strokes = std::move(all);
        }
    return scene;
}

// One table: a column per workload, a row per stage, ms per frame.
void print_table(const char* title, std::vector<Workload>& workloads, int reps) {
    const std::vector<Row>& rows = stage_rows();
    std::vector<std::vector<double>> table;
    std::vector<double> totals;
    for (Workload& w : workloads) {
        make_candidates(w);
        std::vector<std::vector<double>> per(rows.size());
        std::vector<double> tot;
        for (int r = 0; r < reps; ++r) {
            ib::SynthesisProfile p;
            const auto t0 = Clock::now();
            synthesize(w, ib::Selection::Exact, &p, {kFrames});
            tot.push_back(seconds_since(t0) * 1e3 / double(p.frames));
            for (size_t k = 0; k < rows.size(); ++k) per[k].push_back(p.*(rows[k].field) * 1e3 / double(p.frames));
        }
        std::vector<double> col;
        for (auto& v : per) col.push_back(median(v));
        table.push_back(col);
        totals.push_back(median(tot));
    }
    std::printf("\n-- %s: ms per frame, exact selection, one thread --\n%-40s", title, "workload");
    for (const Workload& w : workloads) std::printf(" %12s", w.name.c_str());
    std::printf("\n%-40s", "# key strokes (both keys)");
    for (const Workload& w : workloads) std::printf(" %12zu", w.strokes[0].size() + w.strokes[1].size());
    std::printf("\n%-40s", "# candidate strokes");
    for (const Workload& w : workloads) std::printf(" %12zu", w.candidates[0].size() + w.candidates[1].size());
    std::printf("\n%-40s", "# density grid cells");
    for (const Workload& w : workloads) std::printf(" %12zu", w.grid.size());
    std::printf("\n");
    for (size_t k = 0; k < rows.size(); ++k) {
        std::printf("%-40s", rows[k].label);
        for (const auto& col : table) std::printf(" %12.3f", col[k]);
        std::printf("\n");
    }
    std::printf("%-40s", "Total (per frame)");
    for (double t : totals) std::printf(" %12.3f", t);
    std::printf("\n");
}

}  // namespace

int run_scaling_bench(const std::string& samples, int reps) {
    try {
        const Workload base = load("06", samples + "/06_table2/scene.json", -1);
        std::printf("inbetween_bench --scaling: sample 06 (%zu + %zu key strokes, %.0f x %.0f px), %zu inbetweens, "
                    "medians of %d, ink filter off as in the Table 2 rows\n",
                    base.strokes[0].size(), base.strokes[1].size(), base.scene.width, base.scene.height, kFrames,
                    reps);
        std::vector<Workload> canvases;
        for (double px : {512.0, 1024.0, 2048.0, 4096.0})
            canvases.push_back(from_scene(std::to_string(int(px)) + " px", scaled(base.scene, px / base.scene.width)));
        print_table("canvas width (the same drawing scaled)", canvases, reps);
        std::vector<Workload> counts;
        for (int copies : {1, 8, 85})
            counts.push_back(from_scene("x" + std::to_string(copies), replicated(base.scene, copies)));
        print_table("key strokes (the drawing's strokes repeated, offset by up to 4 px)", counts, reps);
        return 0;
    } catch (const ib::Error& e) {
        std::fprintf(stderr, "inbetween_bench: %s\n", e.what());
        return 2;
    }
}

}  // namespace bench
