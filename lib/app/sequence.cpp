#include "app/sequence.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "core/error.h"
#include "core/rng.h"
#include "geom/resample.h"
#include "warp/warp.h"

namespace ib {

namespace {

using Clock = std::chrono::steady_clock;

// Runs jobs 0..n-1 on up to `threads` threads; the first failing job (by
// index, so the error does not depend on scheduling) is rethrown. Progress is
// reported from the calling thread.
void run_jobs(size_t n, int threads, const std::function<void(size_t)>& job,
              const std::function<void(size_t, size_t)>& progress) {
    std::vector<std::exception_ptr> errors(n);
    std::atomic<size_t> next{0}, done{0};
    auto run_one = [&](size_t i) {
        try {
            job(i);
        } catch (...) {
            errors[i] = std::current_exception();
        }
        ++done;
    };
    const int count = std::max(1, std::min<int>(threads, int(n)));
    if (count == 1) {
        for (size_t i = 0; i < n; ++i) {
            run_one(i);
            if (progress) progress(i + 1, n);
        }
    } else {
        std::vector<std::thread> pool;
        for (int k = 0; k < count; ++k)
            pool.emplace_back([&] {
                for (size_t i = next++; i < n; i = next++) run_one(i);
            });
        while (progress && done.load() < n) {
            progress(done.load(), n);
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        for (std::thread& t : pool) t.join();
        if (progress) progress(n, n);
    }
    for (auto& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace

std::vector<Stroke> prepare_key_strokes(const std::vector<Stroke>& strokes, double max_segment) {
    std::vector<Stroke> out;
    for (const Stroke& s : strokes) {
        if (!(arc_length(s) > 0)) continue;
        Stroke p = s;
        subdivide_long_segments(p, max_segment);
        out.push_back(std::move(p));
    }
    return out;
}

SequenceResult run_sequence(const Scene& scene, const RunOptions& options, Warnings& warnings) {
    validate_scene(scene);
    SequenceResult result;
    const Drawing& first = scene.keys.front();
    for (size_t k = 1; k < scene.keys.size(); ++k)
        if (scene.keys[k].width != first.width || scene.keys[k].height != first.height)
            warnings.add(scene.key_paths[k] + ": canvas differs from the first key's; using " +
                         std::to_string(int(first.width)) + "x" + std::to_string(int(first.height)));
    size_t layer_count = 0;
    for (const Drawing& d : scene.keys) layer_count = std::max(layer_count, d.layers.size());
    result.grid = GridSpec::for_canvas(first.width, first.height, scene.params.density);
    const GridSpec& grid = result.grid;

    // Prepared key strokes and candidates, per key and layer.
    const size_t nkeys = scene.keys.size();
    std::vector<std::vector<std::vector<Stroke>>> prepared(nkeys, std::vector<std::vector<Stroke>>(layer_count));
    std::vector<std::vector<std::vector<Candidate>>> candidates(nkeys, std::vector<std::vector<Candidate>>(layer_count));
    const auto t0 = Clock::now();
    run_jobs(
        nkeys * layer_count, options.threads,
        [&](size_t job) {
            const size_t k = job / layer_count, l = job % layer_count;
            if (l >= scene.keys[k].layers.size()) return;
            prepared[k][l] = prepare_key_strokes(scene.keys[k].layers[l].strokes, scene.max_segment);
            for (size_t i = 0; i < prepared[k][l].size(); ++i) {
                const Stroke& s = prepared[k][l][i];
                const uint64_t seed = hash_key({scene.seed, 0x63616e64u /* "cand" */, k, l, uint64_t(int64_t(s.id))});
                std::vector<Candidate> c =
                    generate_candidates(s, int(i), grid, scene.params.density, scene.params.candidates, seed);
                candidates[k][l].insert(candidates[k][l].end(), std::make_move_iterator(c.begin()),
                                        std::make_move_iterator(c.end()));
            }
        },
        nullptr);
    const auto t1 = Clock::now();
    result.stats.candidate_seconds = std::chrono::duration<double>(t1 - t0).count();
    for (size_t k = 0; k < nkeys; ++k) {
        size_t n = 0;
        for (const auto& l : candidates[k]) n += l.size();
        result.stats.candidates_per_key.push_back(n);
    }

    // Synthesis, one job per interval and layer.
    const size_t nintervals = nkeys - 1;
    std::vector<std::vector<FrameSynthesis>> synthesized(nintervals * layer_count);
    const IdentityWarp identity;
    const std::vector<Stroke> no_strokes;
    const std::vector<Candidate> no_candidates;
    run_jobs(
        nintervals * layer_count, options.threads,
        [&](size_t job) {
            const size_t iv = job / layer_count, l = job % layer_count;
            const long f0 = scene.key_frames[iv], f1 = scene.key_frames[iv + 1];
            std::vector<double> times;
            for (long f = f0 + 1; f < f1; ++f) times.push_back(double(f - f0) / double(f1 - f0));
            KeyLayerInput a{int(iv), &prepared[iv][l], &candidates[iv][l]};
            KeyLayerInput b{int(iv + 1), &prepared[iv + 1][l], &candidates[iv + 1][l]};
            const uint64_t seed = hash_key({scene.seed, 0x696e7476u /* "intv" */, iv, l});
            synthesized[job] = synthesize_interval(a, b, identity, grid, times, scene.params, seed);
        },
        options.progress);
    result.stats.synthesis_seconds = std::chrono::duration<double>(Clock::now() - t1).count();

    // Assemble frames in order: key, inbetweens, key, ...
    auto layer_name = [&](size_t l) {
        for (const Drawing& d : scene.keys)
            if (l < d.layers.size() && !d.layers[l].name.empty()) return d.layers[l].name;
        return std::string();
    };
    for (size_t k = 0; k < nkeys; ++k) {
        OutputFrame key;
        key.info = {int(scene.key_frames[k]), k == 0 ? 0.0 : 1.0, true};
        key.interval = -1;
        key.drawing = scene.keys[k];
        key.drawing.width = first.width;
        key.drawing.height = first.height;
        result.frames.push_back(std::move(key));
        if (k + 1 == nkeys) break;
        const long f0 = scene.key_frames[k];
        const size_t count = size_t(scene.key_frames[k + 1] - f0 - 1);
        for (size_t f = 0; f < count; ++f) {
            OutputFrame of;
            of.interval = int(k);
            of.drawing.width = first.width;
            of.drawing.height = first.height;
            for (size_t l = 0; l < layer_count; ++l) {
                FrameSynthesis& fs = synthesized[k * layer_count + l][f];
                of.info = {int(f0 + long(f) + 1), fs.t, false};
                of.drawing.layers.push_back(Layer{layer_name(l), fs.strokes});
                of.layers.push_back(std::move(fs));
            }
            result.frames.push_back(std::move(of));
            ++result.stats.inbetween_frames;
        }
    }
    return result;
}

}  // namespace ib
