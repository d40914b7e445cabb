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

namespace {

// The frames a run assembles: the scene's, within the output range.
struct FrameRange {
    long first, last;
    bool contains(long f) const { return first <= f && f <= last; }
    // Whether any frame in [a, b] is in the range.
    bool overlaps(long a, long b) const { return a <= last && b >= first; }
};

// One run of a scene's frame loop, in stages: which (layer, key) and
// (layer, interval) jobs the frame range needs, candidates per key, every
// needed interval synthesized, then the frames assembled. Jobs are seeded by
// their (layer, key) or (layer, interval) alone, so a frame's content does
// not depend on the range, the thread count or the order jobs run in.
class SequenceRun {
public:
    SequenceRun(const Scene& scene, const RunOptions& options)
        : scene_(scene), options_(options), nlayers_(scene.layers.size()),
          range_{std::max(scene.first_frame, scene.output.first_frame),
                 std::min(scene.last_frame, scene.output.last_frame)} {
        result_.grid = GridSpec::for_canvas(scene.width, scene.height, scene.params.density);
        prepared_.resize(nlayers_);
        candidates_.resize(nlayers_);
        synthesized_.resize(nlayers_);
        held_.resize(nlayers_);
        metrics_.resize(nlayers_);
        density_errors_.resize(nlayers_);
        for (size_t l = 0; l < nlayers_; ++l) {
            const size_t nkeys = scene.layers[l].keys.size(), nintervals = scene.layers[l].intervals.size();
            prepared_[l].resize(nkeys);
            candidates_[l].resize(nkeys);
            synthesized_[l].resize(nintervals);
            held_[l].resize(nintervals);
            metrics_[l].resize(nintervals);
            density_errors_[l].resize(nintervals);
        }
    }

    SequenceResult run() {
        select_jobs();
        make_candidates();
        synthesize_intervals();
        assemble_frames();
        return std::move(result_);
    }

private:
    struct Job {
        size_t layer, index;  // index of a key or of an interval
    };

    // An interval is needed when one of its inbetweens is in the range, or
    // (with metrics) its second key, whose row measures the pop into it.
    bool interval_needed(size_t l, size_t i) const {
        const LayerTrack& track = scene_.layers[l];
        const long f0 = track.keys[i].frame, f1 = track.keys[i + 1].frame;
        return (f1 - f0 > 1 && range_.overlaps(f0 + 1, f1 - 1)) || (options_.metrics && range_.contains(f1));
    }

    void select_jobs() {
        for (size_t l = 0; l < nlayers_; ++l) {
            const LayerTrack& track = scene_.layers[l];
            std::vector<bool> key_needed(track.keys.size(), false);
            for (size_t i = 0; i < track.intervals.size(); ++i) {
                if (!interval_needed(l, i)) continue;
                interval_jobs_.push_back({l, i});
                if (!track.intervals[i].hold) key_needed[i] = key_needed[i + 1] = true;
            }
            for (size_t k = 0; k < track.keys.size(); ++k)
                if (key_needed[k]) key_jobs_.push_back({l, k});
        }
    }

    // Prepared key strokes and their candidates (Sec. 3.1), once per key.
    void make_candidates() {
        const auto t0 = Clock::now();
        run_jobs(key_jobs_.size(), options_.threads, [&](size_t job) { make_key_candidates(key_jobs_[job]); }, nullptr);
        result_.stats.candidate_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        for (const Job& w : key_jobs_) {
            result_.stats.candidates += candidates_[w.layer][w.index].size();
            result_.stats.key_strokes += prepared_[w.layer][w.index].size();
        }
    }

    void make_key_candidates(const Job& w) {
        const size_t l = w.layer, k = w.index;
        prepared_[l][k] = prepare_key_strokes(scene_.layers[l].keys[k].strokes, scene_.max_segment);
        for (size_t i = 0; i < prepared_[l][k].size(); ++i) {
            const Stroke& s = prepared_[l][k][i];
            const uint64_t seed = hash_key({scene_.seed, 0x63616e64u /* "cand" */, l, k, uint64_t(int64_t(s.id))});
            std::vector<Candidate> c =
                generate_candidates(s, int(i), result_.grid, scene_.params.density, scene_.params.candidates, seed);
            candidates_[l][k].insert(candidates_[l][k].end(), std::make_move_iterator(c.begin()),
                                     std::make_move_iterator(c.end()));
        }
    }

    void synthesize_intervals() {
        const auto t0 = Clock::now();
        run_jobs(
            interval_jobs_.size(), scene_.params.backend == Backend::Gl ? 1 : options_.threads,
            [&](size_t job) { synthesize_interval_job(interval_jobs_[job]); }, options_.progress);
        result_.stats.synthesis_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    }

    void synthesize_interval_job(const Job& w) {
        const size_t l = w.layer, i = w.index;
        const LayerTrack& track = scene_.layers[l];
        const IntervalSpec& spec = track.intervals[i];
        const long f0 = track.keys[i].frame, f1 = track.keys[i + 1].frame;
        std::vector<double> times;
        for (long f = f0 + 1; f < f1; ++f) times.push_back(spec.spacing(double(f - f0) / double(f1 - f0)));
        const IntervalWarp reg = interval_warp(spec, identity_);
        if (spec.hold) {
            hold_key(track.keys[i], reg, times, held_[l][i]);
            return;
        }
        KeyLayerInput a{int(i), track.keys[i].source, &prepared_[l][i], &candidates_[l][i]};
        KeyLayerInput b{int(i + 1), track.keys[i + 1].source, &prepared_[l][i + 1], &candidates_[l][i + 1]};
        const uint64_t seed = hash_key({scene_.seed, 0x696e7476u /* "intv" */, l, i});
        synthesized_[l][i] = synthesize(a, b, reg, times, seed);
        if (options_.metrics)
            measure_interval(prepared_[l][i], prepared_[l][i + 1], synthesized_[l][i], result_.grid, scene_.params,
                             metrics_[l][i], density_errors_[l][i]);
    }

    // Frite's end marker: the key's own strokes follow the lattice.
    static void hold_key(const LayerKey& key, const IntervalWarp& reg, const std::vector<double>& times,
                         std::vector<std::vector<Stroke>>& frames) {
        const std::vector<Embedding> emb = embed_key_strokes(reg, KeySide::First, key.strokes, key.source);
        std::vector<std::vector<Vec2>> warped;
        for (double t : times) {
            warp_embedded(*reg.warp->at(t), emb, warped);
            std::vector<Stroke> frame = key.strokes;
            for (size_t k = 0; k < frame.size(); ++k) frame[k].points = warped[k];
            frames.push_back(std::move(frame));
        }
    }

    std::vector<FrameSynthesis> synthesize(const KeyLayerInput& a, const KeyLayerInput& b, const IntervalWarp& reg,
                                           const std::vector<double>& times, uint64_t seed) const {
        if (scene_.params.backend != Backend::Gl)
            return synthesize_interval(a, b, reg, result_.grid, times, scene_.params, seed);
#ifdef INBETWEEN_HAVE_GL
        // One context per job, current on this thread only.
        gl::ContextKind kind = gl::ContextKind::Auto;
        gl::parse_context_kind(options_.gl, kind);
        const std::unique_ptr<gl::Context> context = gl::create_context(kind);
        GlDensityEngine engine(*context, result_.grid, scene_.params.density);
        return synthesize_interval(a, b, reg, result_.grid, times, scene_.params, seed, nullptr, &engine);
#else
        throw Error(ErrorKind::Usage, "--backend gl: this build has no GL backend");
#endif
    }

    // Frames in the range; each layer shows a key, an inbetween, a held key or nothing.
    void assemble_frames() {
        for (long f = range_.first; f <= range_.last; ++f) {
            OutputFrame of;
            of.info.frame = int(f);
            of.drawing.width = scene_.width;
            of.drawing.height = scene_.height;
            bool any_inbetween = false;
            for (size_t l = 0; l < nlayers_; ++l) {
                LayerFrameInfo info;
                Layer layer;
                layer.name = scene_.layers[l].name;
                LayerFrame lf = layer_frame(l, f, info, layer);
                any_inbetween = any_inbetween || lf.state == LayerState::Inbetween;
                of.info.layers.push_back(info);
                of.drawing.layers.push_back(std::move(layer));
                of.layers.push_back(std::move(lf));
            }
            if (any_inbetween) ++result_.stats.inbetween_frames;
            result_.frames.push_back(std::move(of));
        }
    }

    LayerFrame layer_frame(size_t l, long f, LayerFrameInfo& info, Layer& layer) const {
        LayerFrame lf = layer_state(l, f, info, layer);
        const LayerTrack& track = scene_.layers[l];
        if (lf.has_metrics && lf.interval >= 0)
            if (const auto& reg = track.intervals[size_t(lf.interval)].registration)
                lf.registration = reg->used ? reg->fit : reg->in_place;
        return lf;
    }

    LayerFrame layer_state(size_t l, long f, LayerFrameInfo& info, Layer& layer) const {
        const LayerTrack& track = scene_.layers[l];
        LayerFrame lf;
        for (size_t k = 0; k < track.keys.size(); ++k) {
            if (track.keys[k].frame == f) {
                lf.state = LayerState::Key;
                info.is_key = true;
                info.t = k == 0 ? 0.0 : 1.0;
                layer.strokes = track.keys[k].strokes;
                if (options_.metrics && k > 0 && !metrics_[l][k - 1].empty()) {
                    // The pop into this key, from its interval's last inbetween.
                    lf.interval = int(k - 1);
                    lf.has_metrics = true;
                    lf.metrics = metrics_[l][k - 1].back();
                    std::vector<double> lengths;
                    for (const Stroke& s : prepared_[l][k]) lengths.push_back(arc_length(s));
                    lf.key_median_length = median_of(lengths);
                }
                return lf;
            }
            if (k + 1 < track.keys.size() && track.keys[k].frame < f && f < track.keys[k + 1].frame) {
                const size_t index = size_t(f - track.keys[k].frame - 1);
                lf.interval = int(k);
                if (track.intervals[k].hold) {
                    lf.state = LayerState::Hold;
                    info.t = track.intervals[k].spacing(double(f - track.keys[k].frame) /
                                                        double(track.keys[k + 1].frame - track.keys[k].frame));
                    layer.strokes = held_[l][k][index];
                } else {
                    lf.state = LayerState::Inbetween;
                    lf.synthesis = synthesized_[l][k][index];
                    if (options_.metrics) {
                        lf.has_metrics = true;
                        lf.metrics = metrics_[l][k][index];
                        lf.E_d = density_errors_[l][k][index];
                    }
                    info.t = lf.synthesis.t;
                    layer.strokes = lf.synthesis.strokes;
                }
                return lf;
            }
        }
        return lf;
    }

    const Scene& scene_;
    const RunOptions& options_;
    const size_t nlayers_;
    const FrameRange range_;
    const IdentityWarp identity_;
    SequenceResult result_;
    std::vector<Job> key_jobs_, interval_jobs_;
    // Per layer: per key, prepared strokes and candidates; per interval,
    // synthesized or held frames and their metrics.
    std::vector<std::vector<std::vector<Stroke>>> prepared_;
    std::vector<std::vector<std::vector<Candidate>>> candidates_;
    std::vector<std::vector<std::vector<FrameSynthesis>>> synthesized_;
    std::vector<std::vector<std::vector<std::vector<Stroke>>>> held_;
    std::vector<std::vector<std::vector<FrameMetrics>>> metrics_;
    std::vector<std::vector<std::vector<double>>> density_errors_;
};

}  // namespace

SequenceResult run_sequence(const Scene& scene, const RunOptions& options, Warnings&) {
    validate_scene(scene);
    check_limits(scene, options.limits);
    return SequenceRun(scene, options).run();
}

}  // namespace ib
