// inbetween_bench: the paper's Table 2 on our code. Per workload: candidate
// generation (pre-process) time, the per-frame breakdown of synthesis
// averaged over the interval's frames, the naive reference of Algorithm 1 in
// the same process (same picks checked, speed ratio), and peak memory.
// Medians over --reps repetitions, one thread.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include "process_bench.h"
#include "scaling_bench.h"
#include "workload.h"
#include "app/auto_register.h"
#include "app/outputs.h"
#include "app/scene.h"
#include "app/scene_file.h"
#include "app/sequence.h"
#include "core/error.h"
#include "core/rng.h"
#include "warp/registration.h"
#ifdef INBETWEEN_HAVE_GL
#include "density/gl/gl_density.h"
#include "gl/context.h"
#endif

namespace {

namespace fs = std::filesystem;
using bench::Clock;
using bench::median;
using bench::seconds_since;
using bench::synthesize;
using bench::Workload;

long peak_rss_kb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

// One interval on one and on two threads (frames prepared ahead: lib/synth/
// interval.h), runs interleaved, medians of wall time per frame; the
// frames' picks must be the same.
void print_thread_rows(const std::vector<Workload>& workloads, int reps) {
    std::printf("\n-- one interval, exact selection: --threads 1 vs 2 (wall ms per frame) --\n");
    std::vector<double> one, two;
    std::vector<std::string> same;
    for (const Workload& w : workloads) {
        std::vector<double> t1, t2;
        std::vector<ib::FrameSynthesis> a, b;
        for (int r = 0; r < reps; ++r) {
            auto t0 = Clock::now();
            a = synthesize(w, ib::Selection::Exact, nullptr, {SIZE_MAX, nullptr, false, 1});
            t1.push_back(seconds_since(t0) * 1e3 / double(a.size()));
            t0 = Clock::now();
            b = synthesize(w, ib::Selection::Exact, nullptr, {SIZE_MAX, nullptr, false, 2});
            t2.push_back(seconds_since(t0) * 1e3 / double(b.size()));
        }
        size_t equal = 0;
        for (size_t f = 0; f < a.size() && f < b.size(); ++f) equal += a[f].refs == b[f].refs && a[f].strokes.size() == b[f].strokes.size();
        one.push_back(median(t1));
        two.push_back(median(t2));
        same.push_back(std::to_string(equal) + "/" + std::to_string(a.size()));
    }
    std::printf("%-40s", "1 thread");
    for (double t : one) std::printf(" %14.3f", t);
    std::printf("\n%-40s", "2 threads");
    for (double t : two) std::printf(" %14.3f", t);
    std::printf("\n%-40s", "speed-up");
    for (size_t i = 0; i < one.size(); ++i) std::printf(" %13.2fx", one[i] / two[i]);
    std::printf("\n%-40s", "frames with identical picks");
    for (const std::string& s : same) std::printf(" %14s", s.c_str());
    std::printf("\n");
}


}  // namespace

// Automatic registration of `keys` keys alternating between a sample's two
// keys (`threads` workers): what a long scene of keys at every frame or two
// pays before any synthesis. Sample 01's keys are drawn in place (no fit);
// sample 04's lie 200 px apart (every interval is fitted, each distinct pair
// once).
void alternating_intervals(const std::string& samples, const std::string& sample, int keys, int threads,
                           const char* label, int reps) {
    ib::Warnings warnings;
    const ib::Drawing k1 = ib::read_drawing_file(samples + "/" + sample + "/key1.json", warnings);
    const ib::Drawing k2 = ib::read_drawing_file(samples + "/" + sample + "/key2.json", warnings);
    ib::Scene scene;
    scene.width = k1.width;
    scene.height = k1.height;
    ib::LayerTrack track;
    for (int k = 0; k < keys; ++k) {
        ib::LayerKey key;
        key.frame = 2 * k;
        key.strokes = (k % 2 ? k2 : k1).layers[0].strokes;
        track.keys.push_back(std::move(key));
    }
    track.intervals.resize(size_t(keys) - 1);
    scene.last_frame = track.keys.back().frame;
    scene.layers.push_back(track);
    std::vector<double> times;
    size_t fitted = 0;
    ib::RunRequest request;
    request.threads = threads;
    for (int rep = 0; rep < reps; ++rep) {
        ib::Scene s = scene;
        const auto t0 = Clock::now();
        ib::register_intervals(s, ib::RegisterMode::Auto, warnings, request);
        times.push_back(seconds_since(t0) / (keys - 1));
        fitted = 0;
        for (const ib::IntervalSpec& iv : s.layers[0].intervals) fitted += iv.registration && iv.registration->used;
    }
    std::printf("%-40s %14.2f   (%d intervals, %zu fitted, %d threads)\n", label, median(times) * 1e3, keys - 1,
                fitted, threads);
}

// What the stage tables print, per workload.
struct StageTable {
    std::vector<double> totals, batched_totals, run_totals;
    std::vector<std::vector<double>> table, batched_table;  // per workload, per row (ms per frame)
    std::vector<double> pre, naive_total, ratio;
    std::vector<size_t> counts, frames;
    std::vector<std::string> same;
};

// One workload's candidates, stages (exact and batched) and naive reference.
static void measure_workload(Workload& w, int reps, size_t naive_frames_large, StageTable& t) {
    const std::vector<bench::Row>& rows = bench::stage_rows();
    std::vector<double> cand_times;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = Clock::now();
        bench::make_candidates(w);
        cand_times.push_back(seconds_since(t0));
    }
    t.pre.push_back(median(cand_times));
    t.counts.push_back(w.candidates[0].size() + w.candidates[1].size());
    t.frames.push_back(w.times.size());
    std::vector<std::vector<double>> per_row(std::size(rows));
    std::vector<double> total_times, run_times;
    std::vector<ib::FrameSynthesis> exact;
    for (int r = 0; r < reps; ++r) {
        ib::SynthesisProfile p;
        const auto t0 = Clock::now();
        exact = synthesize(w, ib::Selection::Exact, &p);
        const double total = seconds_since(t0);
        total_times.push_back(total * 1e3 / double(p.frames));
        run_times.push_back((total - p.diagnostics) * 1e3 / double(p.frames));
        for (size_t k = 0; k < std::size(rows); ++k) per_row[k].push_back(p.*(rows[k].field) * 1e3 / double(p.frames));
    }
    std::vector<double> col;
    for (auto& v : per_row) col.push_back(median(v));
    t.table.push_back(col);
    t.totals.push_back(median(total_times));
    t.run_totals.push_back(median(run_times));
    {
        std::vector<std::vector<double>> rows_b(std::size(rows));
        std::vector<double> totals_b;
        for (int r = 0; r < reps; ++r) {
            ib::SynthesisProfile p;
            const auto t0 = Clock::now();
            synthesize(w, ib::Selection::Batched, &p);
            totals_b.push_back(seconds_since(t0) * 1e3 / double(p.frames));
            for (size_t k = 0; k < std::size(rows); ++k) rows_b[k].push_back(p.*(rows[k].field) * 1e3 / double(p.frames));
        }
        std::vector<double> colb;
        for (auto& v : rows_b) colb.push_back(median(v));
        t.batched_table.push_back(colb);
        t.batched_totals.push_back(median(totals_b));
    }
    const size_t naive_frames = w.name == "table2" ? w.times.size() : w.name == "table2_large" ? naive_frames_large : 0;
    if (naive_frames > 0) {
        const auto t0 = Clock::now();
        // The first frames only on large workloads: the strategy's
        // state makes frame k depend on frames before it, not after.
        const auto naive = synthesize(w, ib::Selection::Naive, nullptr, {naive_frames});
        const double naive_ms = seconds_since(t0) * 1e3 / double(naive.size());
        const auto exact_paper = synthesize(w, ib::Selection::Exact, nullptr, {naive_frames, nullptr, true});
        size_t equal = 0;
        for (size_t f = 0; f < naive.size(); ++f) equal += naive[f].refs == exact_paper[f].refs;
        // Exact time on the same first frames, for a fair ratio.
        std::vector<double> first;
        for (int r = 0; r < reps; ++r) {
            const auto t1 = Clock::now();
            synthesize(w, ib::Selection::Exact, nullptr, {naive_frames, nullptr, true});
            first.push_back(seconds_since(t1) * 1e3 / double(naive_frames));
        }
        t.naive_total.push_back(naive_ms);
        t.ratio.push_back(naive_ms / median(first));
        t.same.push_back(std::to_string(equal) + "/" + std::to_string(naive.size()));
    } else {
        t.naive_total.push_back(0);
        t.ratio.push_back(0);
        t.same.push_back("-");
    }
}

// A stage table (rows: the stages, columns: the workloads), ms per frame, and its totals.
static void print_stage_table(const std::vector<std::vector<double>>& table, const std::vector<double>& totals) {
    const std::vector<bench::Row>& rows = bench::stage_rows();
    for (size_t k = 0; k < std::size(rows); ++k) {
        std::printf("%-40s", rows[k].label);
        for (const auto& col : table) std::printf(" %14.3f", col[k]);
        std::printf("\n");
    }
    std::printf("%-40s", "Total (per frame)");
    for (double ms : totals) std::printf(" %14.3f", ms);
}

static void print_cpu_tables(const std::vector<Workload>& workloads, const StageTable& t) {
    const std::vector<bench::Row>& rows = bench::stage_rows();
    std::printf("%-40s", "workload");
    for (const Workload& w : workloads) std::printf(" %14s", w.name.c_str());
    std::printf("\n%-40s", "# candidate strokes");
    for (size_t n : t.counts) std::printf(" %14zu", n);
    std::printf("\n%-40s", "# inbetween frames");
    for (size_t n : t.frames) std::printf(" %14zu", n);
    std::printf("\n%-40s", "candidate generation (pre-process), ms");
    for (double ms : t.pre) std::printf(" %14.2f", ms * 1e3);
    std::printf("\n-- per frame, ms (CPU backend, exact selection) --\n");
    print_stage_table(t.table, t.totals);
    // Stage 9 is measured only for the metrics report: a run without
    // --metrics (SynthesisParams::diagnostics off) costs this much.
    std::printf("\n%-40s", "Total without diagnostics (no --metrics)");
    for (double ms : t.run_totals) std::printf(" %14.3f", ms);
    // The review runs in every run (docs/metrics.md, "Review"): its cost
    // against the frame without it.
    const size_t review_row = size_t(std::find_if(std::begin(rows), std::end(rows), [](const bench::Row& r) {
                                         return r.field == &ib::SynthesisProfile::review;
                                     }) - std::begin(rows));
    std::printf("\n%-40s", "review signals: + share of a frame");
    for (size_t k = 0; k < t.table.size(); ++k) {
        const double review = review_row < rows.size() ? t.table[k][review_row] : 0.0;
        std::printf(" %13.1f%%", 100 * review / std::max(1e-12, t.run_totals[k] - review));
    }
    std::printf("\n-- per frame, ms (CPU backend, batched selection: Algorithm 2, gamma 1/2, omega 1/4) --\n");
    print_stage_table(t.batched_table, t.batched_totals);
}

#ifdef INBETWEEN_HAVE_GL
static void print_gl_rows(const std::vector<Workload>& workloads, int reps) {
    const std::vector<bench::Row>& rows = bench::stage_rows();
    // The GL backend (one context, made current here).
    const std::unique_ptr<ib::gl::Context> context = ib::gl::create_context(ib::gl::ContextKind::Auto);
    std::printf("\n-- GL backend (%s, %s) --\n", context->kind().c_str(), context->renderer().c_str());
    for (const ib::Selection sel : {ib::Selection::Exact, ib::Selection::Batched}) {
        std::vector<std::vector<double>> gl_table;
        std::vector<double> gl_totals;
        std::vector<std::string> gl_same;
        for (const Workload& w : workloads) {
            ib::GlDensityEngine engine(*context, w.grid, w.scene.params.density);
            std::vector<std::vector<double>> per(std::size(rows));
            std::vector<double> tot;
            std::vector<ib::FrameSynthesis> frames;
            for (int r = 0; r < reps; ++r) {
                ib::SynthesisProfile p;
                const auto t0 = Clock::now();
                frames = synthesize(w, sel, &p, {SIZE_MAX, &engine});
                tot.push_back(seconds_since(t0) * 1e3 / double(p.frames));
                for (size_t k = 0; k < std::size(rows); ++k) per[k].push_back(p.*(rows[k].field) * 1e3 / double(p.frames));
            }
            std::vector<double> col;
            for (auto& v : per) col.push_back(median(v));
            gl_table.push_back(col);
            gl_totals.push_back(median(tot));
            // The same strokes as the CPU backend with the same selection,
            // frame by frame (sets; with the strategy on, one differing pick
            // also changes the frames after it).
            const auto cpu = synthesize(w, sel, nullptr);
            size_t picks = 0, same = 0;
            for (size_t f = 0; f < cpu.size(); ++f) {
                std::vector<std::pair<int, int>> a, b, common;
                for (const auto& r : cpu[f].refs) a.emplace_back(int(r.side), r.index);
                for (const auto& r : frames[f].refs) b.emplace_back(int(r.side), r.index);
                std::sort(a.begin(), a.end());
                std::sort(b.begin(), b.end());
                std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
                picks += std::max(a.size(), b.size());
                same += common.size();
            }
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.1f%%", picks ? 100.0 * double(same) / double(picks) : 100.0);
            gl_same.push_back(buf);
        }
        std::printf("   %s selection\n", sel == ib::Selection::Exact ? "exact" : "batched");
        print_stage_table(gl_table, gl_totals);
        std::printf("\n%-40s", "strokes shared with the CPU backend");
        for (const std::string& s2 : gl_same) std::printf(" %14s", s2.c_str());
        std::printf("\n");
    }
}
#endif

static void print_reference_rows(const StageTable& t) {
    std::printf("\n-- naive reference of Algorithm 1 (full recomputation after every pick) --\n%-40s", "naive total per frame, ms");
    for (double ms : t.naive_total) std::printf(" %14.1f", ms);
    std::printf("\n%-40s", "speed-up (naive / exact)");
    for (double r : t.ratio) std::printf(" %13.0fx", r);
    std::printf("\n%-40s", "frames with identical picks");
    for (const std::string& s : t.same) std::printf(" %14s", s.c_str());
    std::printf("\n-- scaling --\n%-40s", "ms per frame per 1,000 candidates");
    for (size_t i = 0; i < t.totals.size(); ++i) std::printf(" %14.3f", t.totals[i] / (double(t.counts[i]) / 1000));
    std::printf("\n");

}

// The whole pipeline, registration and memory.
static void print_pipeline_rows(const std::string& samples, int reps) {
    // The whole pipeline as the CLI runs it on the ~1,000 workload: load,
    // synthesize, write SVG for every frame.
    std::vector<double> whole;
    const fs::path out = fs::temp_directory_path() / "inbetween_bench_out";
    for (int r = 0; r < reps; ++r) {
        fs::remove_all(out);
        const auto t0 = Clock::now();
        ib::Warnings warnings;
        ib::Scene scene = ib::load_scene_file(samples + "/06_table2/scene.json", warnings);
        scene.output.directory = out.string();
        ib::OutputFolder folder(scene.output.directory, {});
        ib::FrameFiles files(scene, ib::RunRequest{}, [&](const std::string& path, std::string&& content) { folder.write(path, content); });
        ib::run_sequence(scene, ib::RunRequest{}, [&](ib::OutputFrame&& f) { files.add(f); });
        files.finish();
        folder.commit();
        whole.push_back(seconds_since(t0));
    }
    fs::remove_all(out);
    std::printf("%-40s %14.1f\n", "whole run of 06_table2 (load, synthesize, write 48 SVG), ms", median(whole) * 1e3);
    // Automatic registration (warp/registration) of the Table 2 key pairs,
    // key 2 turned by 30 degrees about the canvas centre and shifted 60 px.
    for (const char* sample : {"06_table2", "07_table2_large"}) {
        ib::Warnings warnings;
        const ib::Drawing k1 = ib::read_drawing_file(samples + "/" + sample + "/key1.json", warnings);
        ib::Drawing k2 = ib::read_drawing_file(samples + "/" + sample + "/key2.json", warnings);
        const ib::Vec2 c(k2.width / 2, k2.height / 2);
        const double a = M_PI / 6;
        for (ib::Stroke& st : k2.layers[0].strokes)
            for (ib::Vec2& p : st.points) {
                const ib::Vec2 d = p - c;
                p = c + ib::Vec2(std::cos(a) * d.x - std::sin(a) * d.y + 60, std::sin(a) * d.x + std::cos(a) * d.y);
            }
        std::vector<double> times;
        ib::Registration r;
        for (int rep = 0; rep < reps; ++rep) {
            const auto t0 = Clock::now();
            r = ib::register_keys(k1.layers[0].strokes, k2.layers[0].strokes);
            times.push_back(seconds_since(t0));
        }
        const std::string label = "registration " + std::to_string(k1.layers[0].strokes.size()) + "/" +
                                  std::to_string(k2.layers[0].strokes.size()) + " strokes, ms";
        std::printf("%-40s %14.1f   (residual %.2f px, in place %.2f px)\n", label.c_str(), median(times) * 1e3,
                    r.fit.mean, r.identity_fit.mean);
    }
    alternating_intervals(samples, "01_style", 201, 1, "registration of short intervals, ms each", reps);
    alternating_intervals(samples, "04_moving", 800, 2, "registration of 799 alternating, ms each", reps);
    std::printf("%-40s %14ld\n", "peak memory (max RSS), KiB", peak_rss_kb());
}

int main(int argc, char** argv) {
    CLI::App app{"inbetween_bench: Table 2 of the paper on this build (one thread, medians)", "inbetween_bench"};
    std::string samples = std::string(INBETWEEN_SOURCE_DIR) + "/samples";
    int reps = 5;
    size_t naive_frames_large = 6;
    app.add_option("--samples", samples, "The samples folder");
    app.add_option("--reps", reps, "Repetitions (medians are reported)")->check(CLI::Range(1, 100));
    app.add_option("--naive-frames-large", naive_frames_large,
                   "Frames of the naive reference on the ~4,300 workload (it takes seconds per frame; 0: skip)");
    std::string process, baseline;
    bool threads_only = false;
    app.add_flag("--threads-only", threads_only, "Only the --threads 1 vs 2 rows");
    app.add_option("--process", process,
                   "Measure this inbetween executable as whole processes instead (startup, memory, threads)");
    app.add_option("--baseline", baseline, "With --process: another executable measured in the same run");
    bool scaling = false;
    app.add_flag("--scaling", scaling, "Only the cost per frame against canvas size and key-stroke count");
    CLI11_PARSE(app, argc, argv);
    if (!process.empty()) return bench::run_process_bench(process, baseline, samples, reps);
    if (scaling) return bench::run_scaling_bench(samples, reps);

    try {
        std::vector<Workload> workloads;
        workloads.push_back(bench::load("table2", samples + "/06_table2/scene.json", -1));
        workloads.push_back(bench::load("table2_large", samples + "/07_table2_large/scene.json", -1));
        workloads.push_back(bench::load("x16k", samples + "/07_table2_large/scene.json", 36));

        if (threads_only) {
            for (Workload& w : workloads) bench::make_candidates(w);
            print_thread_rows(workloads, reps);
            return 0;
        }
        std::printf("inbetween_bench: %d repetitions, medians, one thread, CPU backend\n\n", reps);
        StageTable table;
        for (Workload& w : workloads) measure_workload(w, reps, naive_frames_large, table);
        print_cpu_tables(workloads, table);
#ifdef INBETWEEN_HAVE_GL
        print_gl_rows(workloads, reps);
#endif
        print_thread_rows(workloads, reps);
        print_reference_rows(table);
        print_pipeline_rows(samples, reps);
    } catch (const ib::Error& e) {
        std::fprintf(stderr, "inbetween_bench: %s\n", e.what());
        return 3;
    }
    return 0;
}
