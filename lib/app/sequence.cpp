#include "app/sequence.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <exception>
#include <thread>

#include "core/error.h"
#include "core/rng.h"
#include "geom/resample.h"
#include "metrics/interval_metrics.h"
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

std::optional<Backend> parse_backend(const std::string& name) {
    if (name == "cpu") return Backend::Cpu;
    if (name == "gl") return Backend::Gl;
    if (name == "auto") return Backend::Auto;
    return std::nullopt;
}

Backend resolve_backend(Backend requested) {
    if (requested != Backend::Auto) return requested;
#ifdef INBETWEEN_HAVE_GL
    try {
        const std::unique_ptr<gl::Context> context = gl::create_context(gl::ContextKind::EGL);
        if (context->make_current() && !gl::is_software_renderer(context->renderer())) return Backend::Gl;
    } catch (const Error&) {
        // No EGL here: the CPU.
    }
#endif
    return Backend::Cpu;
}

IntervalWarp interval_warp(const IntervalSpec& spec, const Warp& identity) {
    IntervalWarp reg;
    static_cast<StrokeBinding&>(reg) = spec;
    reg.warp = spec.lattice ? static_cast<const Warp*>(spec.lattice.get()) : &identity;
    return reg;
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
// (layer, interval) jobs the frame range needs, candidates per key, then the
// needed intervals synthesized while their frames are assembled and handed
// on in frame order as soon as every layer has its part. Jobs are seeded by
// their (layer, key) or (layer, interval) alone, so a frame's content does
// not depend on the range, the thread count or the order jobs run in.
class SequenceRun {
public:
    SequenceRun(const Scene& scene, const RunOptions& options, const FrameSink& sink)
        : scene_(scene), options_(options), sink_(sink), nlayers_(scene.layers.size()),
          range_{std::max(scene.first_frame, scene.output.first_frame),
                 std::min(scene.last_frame, scene.output.last_frame)} {
        grid_ = GridSpec::for_canvas(scene.width, scene.height, scene.params.density);
        synthesis_params_ = scene.params;
        synthesis_params_.ink_diagnostics = options.metrics;
        synthesis_params_.diagnostics = options.metrics;
        synthesis_params_.candidates.max_ink_offset = ink_offset_for(scene.params);
        prepared_.resize(nlayers_);
        candidates_.resize(nlayers_);
        pending_.resize(nlayers_);
        measured_.resize(nlayers_);
        for (size_t l = 0; l < nlayers_; ++l) {
            prepared_[l].resize(scene.layers[l].keys.size());
            candidates_[l].resize(scene.layers[l].keys.size());
            measured_[l].resize(scene.layers[l].intervals.size());
        }
        next_frame_ = range_.first;
    }

    SequenceStats run() {
        select_jobs();
        make_candidates();
        synthesize_and_emit();
        return stats_;
    }

    const GridSpec& grid() const { return grid_; }

private:
    struct Job {
        size_t layer, index;  // index of a key or of an interval
    };
    // What an interval's job leaves for its key frame: the pop into the
    // second key (metrics only).
    struct Measured {
        bool done = false;
        FrameMetrics into_key;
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
        // Earliest intervals first, so frames complete (and leave memory) in order.
        std::stable_sort(interval_jobs_.begin(), interval_jobs_.end(), [&](const Job& a, const Job& b) {
            return scene_.layers[a.layer].keys[a.index].frame < scene_.layers[b.layer].keys[b.index].frame;
        });
    }

    // Prepared key strokes and their candidates (Sec. 3.1), once per key.
    void make_candidates() {
        const auto t0 = Clock::now();
        run_jobs(key_jobs_.size(), options_.threads, [&](size_t job) { make_key_candidates(key_jobs_[job]); }, nullptr);
        stats_.candidate_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        stats_.gl_backend = options_.backend == Backend::Gl;
        for (const Job& w : key_jobs_) {
            stats_.candidates += candidates_[w.layer][w.index].size();
            stats_.key_strokes += prepared_[w.layer][w.index].size();
        }
    }

    void make_key_candidates(const Job& w) {
        const size_t l = w.layer, k = w.index;
        prepared_[l][k] = prepare_key_strokes(scene_.layers[l].keys[k].strokes, scene_.max_segment);
        const CandidateParams& cp = synthesis_params_.candidates;
        const std::optional<SegmentIndex> key_ink =
            std::isfinite(cp.max_ink_offset) ? std::optional<SegmentIndex>(key_ink_index(prepared_[l][k])) : std::nullopt;
        for (size_t i = 0; i < prepared_[l][k].size(); ++i) {
            const Stroke& s = prepared_[l][k][i];
            const uint64_t seed = hash_key({scene_.seed, 0x63616e64u /* "cand" */, l, k, uint64_t(int64_t(s.id))});
            std::vector<Candidate> c =
                generate_candidates(s, int(i), grid_, scene_.params.density, cp, seed, key_ink ? &*key_ink : nullptr);
            candidates_[l][k].insert(candidates_[l][k].end(), std::make_move_iterator(c.begin()),
                                     std::make_move_iterator(c.end()));
        }
    }

    // Interval jobs on the worker threads (or inline with one thread or the
    // GL backend); finished frames are handed to the sink from this thread,
    // in order, while later ones are still being made.
    void synthesize_and_emit() {
        const int threads = options_.backend == Backend::Gl ? 1 : options_.threads;
        const size_t n = interval_jobs_.size();
        std::vector<std::exception_ptr> errors(n);
        if (threads <= 1 || n == 0) {
            inline_ = true;
            for (size_t j = 0; j < n && !stopped(j); ++j) run_interval_job(j, errors[j]);
            emit_ready();
        } else {
            run_interval_pool(threads, errors);
        }
        if (sink_error_) std::rethrow_exception(sink_error_);
        for (auto& e : errors)
            if (e) std::rethrow_exception(e);
        if (next_frame_ <= range_.last) throw Error(ErrorKind::Internal, "a frame was never completed");
    }

    void run_interval_pool(int threads, std::vector<std::exception_ptr>& errors) {
        std::atomic<size_t> next{0};
        std::vector<std::thread> pool;
        const size_t n = interval_jobs_.size();
        const int workers = std::min<int>(threads, int(n));
        int running = workers;
        for (int k = 0; k < workers; ++k)
            pool.emplace_back([&] {
                for (size_t j = next++; j < n && !stopped(j); j = next++) run_interval_job(j, errors[j]);
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    --running;
                }
                changed_.notify_all();
            });
        {
            std::unique_lock<std::mutex> lock(mutex_);
            while (next_frame_ <= range_.last && !cancelled_) {
                changed_.wait(lock, [&] { return frame_ready(next_frame_) || running == 0 || cancelled_; });
                if (!frame_ready(next_frame_)) break;  // a job failed: nothing more completes
                lock.unlock();
                emit_ready();
                lock.lock();
            }
        }
        for (std::thread& t : pool) t.join();
    }

    void run_interval_job(size_t j, std::exception_ptr& error) {
        try {
            synthesize_interval_job(j);
        } catch (const Cancelled&) {
        } catch (...) {
            // The first failing job by index is reported, whatever the
            // scheduling: jobs before it go on, jobs after it stop.
            error = std::current_exception();
            size_t first = first_failed_.load();
            while (j < first && !first_failed_.compare_exchange_weak(first, j)) {
            }
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            const Job& w = interval_jobs_[j];
            measured_[w.layer][w.index].done = true;
        }
        changed_.notify_all();
        if (inline_) emit_ready();
    }

    // Whether job j need not run (or go on): the sink failed, or an earlier job did.
    bool stopped(size_t j) const { return cancelled_ || j > first_failed_; }

    void synthesize_interval_job(size_t j) {
        const size_t l = interval_jobs_[j].layer, i = interval_jobs_[j].index;
        const LayerTrack& track = scene_.layers[l];
        const IntervalSpec& spec = track.intervals[i];
        const long f0 = track.keys[i].frame, f1 = track.keys[i + 1].frame;
        std::vector<double> times;
        for (long f = f0 + 1; f < f1; ++f) times.push_back(spec.spacing(double(f - f0) / double(f1 - f0)));
        const IntervalWarp reg = interval_warp(spec, identity_);
        if (spec.hold) {
            hold_key(j, reg, times);
            return;
        }
        const IntervalInput interval{
            {int(i), track.keys[i].source, &prepared_[l][i], &candidates_[l][i]},
            {int(i + 1), track.keys[i + 1].source, &prepared_[l][i + 1], &candidates_[l][i + 1]}, reg, grid_};
        const uint64_t seed = hash_key({scene_.seed, 0x696e7476u /* "intv" */, l, i});
        if (!options_.metrics) {
            synthesize(interval, times, seed, [&](size_t index, FrameSynthesis&& f) {
                deliver(j, f0 + 1 + long(index), inbetween_frame(i, std::move(f)));
            });
            return;
        }
        // The temporal metrics need the whole interval: its frames wait for them.
        std::vector<FrameSynthesis> frames;
        synthesize(interval, times, seed, [&](size_t, FrameSynthesis&& f) { frames.push_back(std::move(f)); });
        const IntervalMetrics measured =
            measure_interval(prepared_[l][i], prepared_[l][i + 1], frames, grid_, scene_.params.density);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            measured_[l][i].into_key = measured.into_second_key;
        }
        for (size_t k = 0; k < frames.size(); ++k) {
            LayerFrame lf = inbetween_frame(i, std::move(frames[k]));
            lf.has_metrics = true;
            lf.metrics = measured.frames[k];
            lf.E_d = measured.density_errors[k];
            deliver(j, f0 + 1 + long(k), std::move(lf));
        }
    }

    static LayerFrame inbetween_frame(size_t interval, FrameSynthesis&& f) {
        LayerFrame lf;
        lf.state = LayerState::Inbetween;
        lf.interval = int(interval);
        lf.synthesis = std::move(f);
        return lf;
    }

    // Frite's end marker: the key's own strokes follow the lattice.
    void hold_key(size_t j, const IntervalWarp& reg, const std::vector<double>& times) {
        const size_t l = interval_jobs_[j].layer, i = interval_jobs_[j].index;
        const LayerKey& key = scene_.layers[l].keys[i];
        const std::vector<Embedding> emb = embed_key_strokes(reg, KeySide::First, key.strokes, key.source);
        std::vector<std::vector<Vec2>> warped;
        for (size_t k = 0; k < times.size(); ++k) {
            warp_embedded(*reg.warp->at(times[k]), emb, warped);
            LayerFrame lf;
            lf.state = LayerState::Hold;
            lf.interval = int(i);
            lf.synthesis.t = times[k];
            lf.synthesis.strokes = key.strokes;
            for (size_t s = 0; s < key.strokes.size(); ++s) lf.synthesis.strokes[s].points = warped[s];
            deliver(j, key.frame + 1 + long(k), std::move(lf));
        }
    }

    void synthesize(const IntervalInput& interval, const std::vector<double>& times, uint64_t seed,
                    const FrameConsumer& consume) const {
        if (options_.backend != Backend::Gl) {
            // Threads the jobs leave idle prepare frames ahead within a job.
            const int per_job = options_.threads >= 2 * int(interval_jobs_.size()) ? 2 : 1;
            synthesize_interval(interval, times, synthesis_params_, seed, consume, {nullptr, per_job, nullptr});
            return;
        }
#ifdef INBETWEEN_HAVE_GL
        // One context per job, current on this thread only.
        gl::ContextKind kind = gl::ContextKind::Auto;
        gl::parse_context_kind(options_.gl, kind);
        const std::unique_ptr<gl::Context> context = gl::create_context(kind);
        GlDensityEngine engine(*context, grid_, scene_.params.density);
        // The sink may render with a context of its own (PNG output).
        const FrameConsumer consume_here = [&](size_t index, FrameSynthesis&& f) {
            consume(index, std::move(f));
            if (!context->make_current()) throw Error(ErrorKind::Internal, "cannot make the GL context current again");
        };
        synthesize_interval(interval, times, synthesis_params_, seed, consume_here, {&engine, 1, nullptr});
#else
        throw Error(ErrorKind::Usage, "--backend gl: this build has no GL backend");
#endif
    }

    // Job j's layer's finished part of frame f (outside the range: dropped).
    void deliver(size_t j, long f, LayerFrame&& lf) {
        if (stopped(j)) throw Cancelled{};
        if (!range_.contains(f)) return;
        const size_t l = interval_jobs_[j].layer;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stats_.synthesis_seconds += lf.synthesis.seconds;
            pending_[l].emplace(f, std::move(lf));
            stats_.peak_held_frames = std::max(stats_.peak_held_frames, ++held_);
        }
        changed_.notify_all();
        if (inline_) emit_ready();
    }

    // Where layer l's part of frame f comes from.
    struct Source {
        LayerState state = LayerState::None;
        size_t key = 0;  // Key: the key; Inbetween / Hold: the interval's first key
    };
    Source layer_source(size_t l, long f) const {
        const LayerTrack& track = scene_.layers[l];
        for (size_t k = 0; k < track.keys.size(); ++k) {
            if (track.keys[k].frame == f) return {LayerState::Key, k};
            if (k + 1 < track.keys.size() && track.keys[k].frame < f && f < track.keys[k + 1].frame)
                return {track.intervals[k].hold ? LayerState::Hold : LayerState::Inbetween, k};
        }
        return {};
    }

    // Whether a key frame's row waits for the interval before it (metrics).
    bool key_waits_for_metrics(size_t l, size_t k) const {
        return options_.metrics && k > 0 && !scene_.layers[l].intervals[k - 1].hold;
    }

    // Called with mutex_ held, or from the only thread.
    bool frame_ready(long f) const {
        if (f > range_.last) return false;
        for (size_t l = 0; l < nlayers_; ++l) {
            const Source src = layer_source(l, f);
            if (src.state == LayerState::Inbetween || src.state == LayerState::Hold) {
                if (!pending_[l].count(f)) return false;
            } else if (src.state == LayerState::Key && key_waits_for_metrics(l, src.key)) {
                if (!measured_[l][src.key - 1].done) return false;
            }
        }
        return true;
    }

    // Hands on every completed frame, in order (from the calling thread).
    void emit_ready() {
        if (emitting_ || sink_error_) return;  // the sink's own writes do not re-enter
        emitting_ = true;
        while (true) {
            OutputFrame frame;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (!frame_ready(next_frame_)) break;
                frame = assemble_frame(next_frame_++);
            }
            try {
                sink_(std::move(frame));
                if (options_.progress) options_.progress(size_t(next_frame_ - range_.first), size_t(range_.last - range_.first + 1));
            } catch (...) {
                sink_error_ = std::current_exception();
                cancelled_ = true;
                break;
            }
        }
        emitting_ = false;
    }

    // Each layer shows a key, an inbetween, a held key or nothing (mutex_ held).
    OutputFrame assemble_frame(long f) {
        OutputFrame of;
        of.info.frame = f;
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
        if (any_inbetween) ++stats_.inbetween_frames;
        return of;
    }

    LayerFrame layer_frame(size_t l, long f, LayerFrameInfo& info, Layer& layer) {
        const Source src = layer_source(l, f);
        const LayerTrack& track = scene_.layers[l];
        LayerFrame lf;
        if (src.state == LayerState::Key) {
            lf = key_frame(l, src.key);
            info.is_key = true;
            info.t = src.key == 0 ? 0.0 : 1.0;
            layer.strokes = track.keys[src.key].strokes;
        } else if (src.state != LayerState::None) {
            auto it = pending_[l].find(f);
            lf = std::move(it->second);
            pending_[l].erase(it);
            --held_;
            info.t = lf.synthesis.t;
            layer.strokes = lf.state == LayerState::Hold ? std::move(lf.synthesis.strokes) : lf.synthesis.strokes;
            if (lf.state == LayerState::Hold) lf.synthesis = FrameSynthesis{};
        }
        if (lf.has_metrics && lf.interval >= 0)
            if (const auto& reg = track.intervals[size_t(lf.interval)].registration)
                lf.registration = reg->used ? reg->fit : reg->in_place;
        return lf;
    }

    // A key verbatim; with metrics, the pop into it from its interval's last inbetween.
    LayerFrame key_frame(size_t l, size_t k) const {
        LayerFrame lf;
        lf.state = LayerState::Key;
        if (!key_waits_for_metrics(l, k)) return lf;
        lf.interval = int(k - 1);
        lf.has_metrics = true;
        lf.metrics = measured_[l][k - 1].into_key;
        std::vector<double> lengths;
        for (const Stroke& s : prepared_[l][k]) lengths.push_back(arc_length(s));
        lf.key_median_length = median_of(lengths);
        return lf;
    }

    struct Cancelled {};

    const Scene& scene_;
    const RunOptions& options_;
    const FrameSink& sink_;
    const size_t nlayers_;
    const FrameRange range_;
    const IdentityWarp identity_;
    GridSpec grid_;
    SynthesisParams synthesis_params_;  // the scene's, with the ink diagnostics when metrics are asked for
    SequenceStats stats_;
    std::vector<Job> key_jobs_, interval_jobs_;
    // Per layer and key: prepared strokes and candidates.
    std::vector<std::vector<std::vector<Stroke>>> prepared_;
    std::vector<std::vector<std::vector<Candidate>>> candidates_;
    // Guarded by mutex_: per layer, finished parts of frames not yet handed
    // on; per layer and interval, whether its job ended and its key's pop.
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<std::map<long, LayerFrame>> pending_;
    std::vector<std::vector<Measured>> measured_;
    long next_frame_ = 0;
    size_t held_ = 0;  // layer parts in pending_
    // Set on the calling thread (or the only one).
    bool inline_ = false, emitting_ = false;
    std::atomic<bool> cancelled_{false};           // the sink failed
    std::atomic<size_t> first_failed_{SIZE_MAX};   // the first failing job
    std::exception_ptr sink_error_;
};

}  // namespace

SequenceStats run_sequence(const Scene& scene, const RunOptions& options, const FrameSink& sink) {
    validate_scene(scene);
    check_limits(scene, options.limits);
    return SequenceRun(scene, options, sink).run();
}

SequenceResult run_sequence(const Scene& scene, const RunOptions& options) {
    SequenceResult result;
    result.grid = GridSpec::for_canvas(scene.width, scene.height, scene.params.density);
    result.stats = run_sequence(
        scene, options, [&](OutputFrame&& f) { result.frames.push_back(std::move(f)); });
    return result;
}

}  // namespace ib
