#include "app/sequence.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "core/error.h"
#include "core/rng.h"
#include "geom/resample.h"
#include "metrics/density_error.h"
#ifdef INBETWEEN_HAVE_GL
#include "density/gl/gl_density.h"
#include "gl/context.h"
#endif
#include "synth/key_embedding.h"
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

std::vector<TrackedStroke> tracked_key_strokes(const std::vector<Stroke>& prepared, int side) {
    std::vector<TrackedStroke> out;
    for (size_t i = 0; i < prepared.size(); ++i)
        out.push_back({side, int(i), prepared[i].points, {}, arc_length(prepared[i])});
    return out;
}

std::vector<TrackedStroke> tracked_strokes(const FrameSynthesis& f) {
    std::vector<TrackedStroke> out;
    for (size_t i = 0; i < f.strokes.size(); ++i)
        out.push_back({int(f.refs[i].side), f.refs[i].key_stroke, f.strokes[i].points, f.flow[i], arc_length(f.strokes[i])});
    return out;
}

IntervalWarp interval_warp(const IntervalSpec& spec, const Warp& identity) {
    IntervalWarp reg;
    reg.warp = spec.lattice ? static_cast<const Warp*>(spec.lattice.get()) : &identity;
    reg.stroke_unit[0] = spec.stroke_unit[0];
    reg.stroke_unit[1] = spec.stroke_unit[1];
    reg.allow_outside = spec.allow_outside;
    reg.require_unit = spec.require_unit;
    return reg;
}

void measure_interval(const std::vector<Stroke>& first_key, const std::vector<Stroke>& second_key,
                      const std::vector<FrameSynthesis>& frames, const GridSpec& grid, const SynthesisParams& params,
                      std::vector<FrameMetrics>& metrics, std::vector<double>& density_errors) {
    std::vector<MetricsFrame> seq;
    seq.push_back({tracked_key_strokes(first_key, 0), false});
    for (const FrameSynthesis& f : frames) seq.push_back({tracked_strokes(f), true});
    seq.push_back({tracked_key_strokes(second_key, 1), true});
    MetricsParams mp;
    mp.neighbourhood = params.density.lattice_cell;
    metrics = temporal_metrics(seq, mp);
    density_errors.clear();
    for (const FrameSynthesis& f : frames)
        density_errors.push_back(density_error(f.target_integral, f.strokes, grid, params.density));
}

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

SequenceResult run_sequence(const Scene& scene, const RunOptions& options, Warnings&) {
    validate_scene(scene);
    check_limits(scene, options.limits);
    SequenceResult result;
    result.grid = GridSpec::for_canvas(scene.width, scene.height, scene.params.density);
    const GridSpec& grid = result.grid;
    const size_t nlayers = scene.layers.size();

    // Jobs over (layer, key): prepared key strokes and candidates. A key only
    // shown held (before an end marker) or never synthesized needs none.
    struct KeyWork {
        size_t layer, key;
    };
    std::vector<KeyWork> key_jobs;
    std::vector<std::vector<std::vector<Stroke>>> prepared(nlayers);
    std::vector<std::vector<std::vector<Candidate>>> candidates(nlayers);
    for (size_t l = 0; l < nlayers; ++l) {
        const LayerTrack& track = scene.layers[l];
        prepared[l].resize(track.keys.size());
        candidates[l].resize(track.keys.size());
        for (size_t k = 0; k < track.keys.size(); ++k) {
            const bool before = k > 0 && !track.intervals[k - 1].hold;
            const bool after = k + 1 < track.keys.size() && !track.intervals[k].hold;
            if (before || after) key_jobs.push_back({l, k});
        }
    }
    const auto t0 = Clock::now();
    run_jobs(
        key_jobs.size(), options.threads,
        [&](size_t job) {
            const size_t l = key_jobs[job].layer, k = key_jobs[job].key;
            prepared[l][k] = prepare_key_strokes(scene.layers[l].keys[k].strokes, scene.max_segment);
            for (size_t i = 0; i < prepared[l][k].size(); ++i) {
                const Stroke& s = prepared[l][k][i];
                const uint64_t seed = hash_key({scene.seed, 0x63616e64u /* "cand" */, l, k, uint64_t(int64_t(s.id))});
                std::vector<Candidate> c =
                    generate_candidates(s, int(i), grid, scene.params.density, scene.params.candidates, seed);
                candidates[l][k].insert(candidates[l][k].end(), std::make_move_iterator(c.begin()),
                                        std::make_move_iterator(c.end()));
            }
        },
        nullptr);
    const auto t1 = Clock::now();
    result.stats.candidate_seconds = std::chrono::duration<double>(t1 - t0).count();
    for (const KeyWork& w : key_jobs) {
        result.stats.candidates += candidates[w.layer][w.key].size();
        result.stats.key_strokes += prepared[w.layer][w.key].size();
    }

    // Jobs over (layer, interval).
    struct IntervalWork {
        size_t layer, interval;
    };
    std::vector<IntervalWork> interval_jobs;
    std::vector<std::vector<std::vector<FrameSynthesis>>> synthesized(nlayers);
    std::vector<std::vector<std::vector<std::vector<Stroke>>>> held(nlayers);
    std::vector<std::vector<std::vector<FrameMetrics>>> metrics(nlayers);
    std::vector<std::vector<std::vector<double>>> density_errors(nlayers);
    for (size_t l = 0; l < nlayers; ++l) {
        synthesized[l].resize(scene.layers[l].intervals.size());
        held[l].resize(scene.layers[l].intervals.size());
        metrics[l].resize(scene.layers[l].intervals.size());
        density_errors[l].resize(scene.layers[l].intervals.size());
        for (size_t i = 0; i < scene.layers[l].intervals.size(); ++i) interval_jobs.push_back({l, i});
    }
    const IdentityWarp identity;
    run_jobs(
        interval_jobs.size(), scene.params.backend == Backend::Gl ? 1 : options.threads,
        [&](size_t job) {
            const size_t l = interval_jobs[job].layer, i = interval_jobs[job].interval;
            const LayerTrack& track = scene.layers[l];
            const IntervalSpec& spec = track.intervals[i];
            const long f0 = track.keys[i].frame, f1 = track.keys[i + 1].frame;
            std::vector<double> times;
            for (long f = f0 + 1; f < f1; ++f) times.push_back(spec.spacing(double(f - f0) / double(f1 - f0)));
            const IntervalWarp reg = interval_warp(spec, identity);
            if (spec.hold) {
                // Frite's end marker: the key's own strokes follow the lattice.
                const std::vector<Stroke>& strokes = track.keys[i].strokes;
                const std::vector<Embedding> emb = embed_key_strokes(reg, KeySide::First, strokes, track.keys[i].source);
                std::vector<std::vector<Vec2>> warped;
                for (double t : times) {
                    warp_embedded(*reg.warp->at(t), emb, warped);
                    std::vector<Stroke> frame = strokes;
                    for (size_t k = 0; k < frame.size(); ++k) frame[k].points = warped[k];
                    held[l][i].push_back(std::move(frame));
                }
                return;
            }
            KeyLayerInput a{int(i), track.keys[i].source, &prepared[l][i], &candidates[l][i]};
            KeyLayerInput b{int(i + 1), track.keys[i + 1].source, &prepared[l][i + 1], &candidates[l][i + 1]};
            const uint64_t seed = hash_key({scene.seed, 0x696e7476u /* "intv" */, l, i});
            if (scene.params.backend == Backend::Gl) {
#ifdef INBETWEEN_HAVE_GL
                // One context per job, current on this thread only.
                gl::ContextKind kind = gl::ContextKind::Auto;
                gl::parse_context_kind(options.gl, kind);
                const std::unique_ptr<gl::Context> context = gl::create_context(kind);
                GlDensityEngine engine(*context, grid, scene.params.density);
                synthesized[l][i] = synthesize_interval(a, b, reg, grid, times, scene.params, seed, nullptr, &engine);
#else
                throw Error(ErrorKind::Usage, "--backend gl: this build has no GL backend");
#endif
            } else {
                synthesized[l][i] = synthesize_interval(a, b, reg, grid, times, scene.params, seed);
            }
            if (options.metrics) measure_interval(prepared[l][i], prepared[l][i + 1], synthesized[l][i], grid,
                                                  scene.params, metrics[l][i], density_errors[l][i]);
        },
        options.progress);
    result.stats.synthesis_seconds = std::chrono::duration<double>(Clock::now() - t1).count();

    // Frames first..last; each layer shows a key, an inbetween, a held key or nothing.
    for (long f = scene.first_frame; f <= scene.last_frame; ++f) {
        OutputFrame of;
        of.info.frame = int(f);
        of.drawing.width = scene.width;
        of.drawing.height = scene.height;
        bool any_inbetween = false;
        for (size_t l = 0; l < nlayers; ++l) {
            const LayerTrack& track = scene.layers[l];
            LayerFrame lf;
            LayerFrameInfo info;
            Layer layer;
            layer.name = track.name;
            for (size_t k = 0; k < track.keys.size(); ++k) {
                if (track.keys[k].frame == f) {
                    lf.state = LayerState::Key;
                    info.is_key = true;
                    info.t = k == 0 ? 0.0 : 1.0;
                    layer.strokes = track.keys[k].strokes;
                    if (options.metrics && k > 0 && !metrics[l][k - 1].empty()) {
                        // The pop into this key, from its interval's last inbetween.
                        lf.interval = int(k - 1);
                        lf.has_metrics = true;
                        lf.metrics = metrics[l][k - 1].back();
                        std::vector<double> lengths;
                        for (const Stroke& s : prepared[l][k]) lengths.push_back(arc_length(s));
                        lf.key_median_length = median_of(lengths);
                    }
                    break;
                }
                if (k + 1 < track.keys.size() && track.keys[k].frame < f && f < track.keys[k + 1].frame) {
                    const size_t index = size_t(f - track.keys[k].frame - 1);
                    lf.interval = int(k);
                    if (track.intervals[k].hold) {
                        lf.state = LayerState::Hold;
                        info.t = track.intervals[k].spacing(double(f - track.keys[k].frame) /
                                                            double(track.keys[k + 1].frame - track.keys[k].frame));
                        layer.strokes = held[l][k][index];
                    } else {
                        lf.state = LayerState::Inbetween;
                        lf.synthesis = synthesized[l][k][index];
                        if (options.metrics) {
                            lf.has_metrics = true;
                            lf.metrics = metrics[l][k][index];
                            lf.E_d = density_errors[l][k][index];
                        }
                        info.t = lf.synthesis.t;
                        layer.strokes = lf.synthesis.strokes;
                        any_inbetween = true;
                    }
                    break;
                }
            }
            of.info.layers.push_back(info);
            of.drawing.layers.push_back(std::move(layer));
            of.layers.push_back(std::move(lf));
        }
        if (any_inbetween) ++result.stats.inbetween_frames;
        result.frames.push_back(std::move(of));
    }
    return result;
}

}  // namespace ib
