#include "app/sequence.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>

#include "app/key_candidates.h"
#include "app/output_frame_queue.h"
#include "app/run_plan.h"
#include "core/error.h"
#include "core/job_pool.h"
#include "core/rng.h"
#include "geom/visibility.h"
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

// Frite's end marker: key `key` (of interval `interval`) held through the
// interval, its own strokes following the lattice and shown as visible at
// each t (stroke visibility); frame k of `times` to `deliver`.
void held_key_frames(const LayerKey& key, size_t interval, const IntervalWarp& reg, const std::vector<double>& times,
                     const std::function<void(size_t, LayerFrame&&)>& deliver) {
    const std::vector<Embedding> emb = embed_key_strokes(reg, KeySide::First, key.strokes, key.source);
    const bool visibility = std::any_of(key.strokes.begin(), key.strokes.end(), has_visibility);
    std::vector<std::vector<Vec2>> warped;
    for (size_t k = 0; k < times.size(); ++k) {
        warp_embedded(*reg.warp->at(times[k]), emb, warped);
        LayerFrame lf;
        lf.state = LayerState::Hold;
        lf.interval = int(interval);
        lf.synthesis.t = times[k];
        lf.synthesis.strokes = key.strokes;
        for (size_t s = 0; s < key.strokes.size(); ++s) lf.synthesis.strokes[s].points = warped[s];
        if (visibility) lf.synthesis.strokes = visible_strokes(lf.synthesis.strokes, times[k]);
        deliver(k, std::move(lf));
    }
}

// An interval on the GL backend: one context per job, current on this
// thread only (`gl_kind`: auto, osmesa or egl).
void synthesize_on_gl(const IntervalInput& interval, const std::vector<double>& times, const SynthesisParams& params,
                      uint64_t seed, const std::string& gl_kind, const FrameConsumer& consume) {
#ifdef INBETWEEN_HAVE_GL
    gl::ContextKind kind = gl::ContextKind::Auto;
    gl::parse_context_kind(gl_kind, kind);
    const std::unique_ptr<gl::Context> context = gl::create_context(kind);
    GlDensityEngine engine(*context, interval.grid, params.density);
    // The sink may render with a context of its own (PNG output).
    const FrameConsumer consume_here = [&](size_t index, FrameSynthesis&& f) {
        consume(index, std::move(f));
        if (!context->make_current()) throw Error(ErrorKind::Internal, "cannot make the GL context current again");
    };
    synthesize_interval(interval, times, params, seed, consume_here, {&engine, 1, nullptr});
#else
    (void)interval, (void)times, (void)params, (void)seed, (void)gl_kind, (void)consume;
    throw Error(ErrorKind::Usage, "--backend gl: this build has no GL backend");
#endif
}

// The scene's parameters as they run (resolved once, here), with the
// diagnostics the metrics report reads.
SynthesisParams run_parameters(const Scene& scene, const RunRequest& options) {
    SynthesisParams p = resolve(scene.params);
    p.ink_diagnostics = options.metrics;
    p.diagnostics = options.metrics;
    return p;
}

LayerFrame inbetween_frame(size_t interval, FrameSynthesis&& f) {
    LayerFrame lf;
    lf.state = LayerState::Inbetween;
    lf.interval = int(interval);
    lf.synthesis = std::move(f);
    return lf;
}

// How the run's interval jobs synthesize: its parameters, on its backend.
struct JobSynthesis {
    SynthesisParams params;
    Backend backend = Backend::Cpu;
    std::string gl;           // the GL context kind, for the GL backend
    int threads_per_job = 1;  // threads the jobs leave idle prepare frames ahead within a job

    void operator()(const IntervalInput& interval, const std::vector<double>& times, uint64_t seed,
                    const FrameConsumer& consume) const {
        if (backend == Backend::Gl) synthesize_on_gl(interval, times, params, seed, gl, consume);
        else synthesize_interval(interval, times, params, seed, consume, {nullptr, threads_per_job, nullptr});
    }
};

// One run of a scene's frame loop, in stages: which (layer, key) and
// (layer, interval) jobs the frame range needs (plan_run), candidates per
// key (make_key_candidates), then the needed intervals synthesized on the
// job pool while their frames are handed on in frame order, as soon as
// every layer has its part (OutputFrameQueue). Jobs are seeded by their
// (layer, key) or (layer, interval) alone, so a frame's content does not
// depend on the range, the thread count or the order jobs run in.
class SequenceRun {
public:
    SequenceRun(const Scene& scene, const RunRequest& options, const FrameSink& sink)
        : scene_(scene), options_(options), sink_(sink), range_(frames_to_make(scene, options)),
          grid_(density_grid(scene)),
          plan_(plan_run(scene, options)),
          synthesize_{run_parameters(scene, options), options.backend, options.gl,
                      options.threads >= 2 * int(plan_.intervals.size()) ? 2 : 1} {}

    SequenceStats run() {
        const auto t0 = Clock::now();
        keys_ = make_key_candidates(scene_, plan_.keys, synthesize_.params, options_.threads);
        stats_.candidate_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        stats_.gl_backend = options_.backend == Backend::Gl;
        stats_.candidates = keys_.candidate_count;
        stats_.key_strokes = keys_.key_stroke_count;
        queue_.emplace(scene_, range_, keys_, options_.metrics);
        synthesize_and_emit();
        stats_.inbetween_frames = queue_->inbetween_frames();
        return stats_;
    }

private:
    // Interval jobs on the pool's workers (or inline with one thread or the
    // GL backend); finished frames are handed to the sink from this thread,
    // in order, while later ones are still being made.
    void synthesize_and_emit() {
        const int threads = options_.backend == Backend::Gl ? 1 : options_.threads;
        into_key_.assign(plan_.intervals.size(), std::nullopt);
        JobPool pool(plan_.intervals.size(), threads, [this](size_t j) { run_interval_job(j); },
                     [this] {
                         std::lock_guard<std::mutex> lock(mutex_);
                         changed_.notify_all();
                     });
        pool_ = &pool;  // before any job runs: they read it
        pool.start();
        if (pool.threaded()) emit_while_running(pool);
        std::exception_ptr job_error;
        try {
            pool.join();
        } catch (...) {
            job_error = std::current_exception();
        }
        if (!job_error) emit_ready();  // frames no job makes (a range of keys only)
        pool_ = nullptr;
        if (sink_error_) std::rethrow_exception(sink_error_);
        if (job_error) std::rethrow_exception(job_error);
        if (!queue_->complete()) throw Error(ErrorKind::Internal, "a frame was never completed");
    }

    // This thread's part while the workers run: hand on frames as they complete.
    void emit_while_running(const JobPool& pool) {
        std::unique_lock<std::mutex> lock(mutex_);
        while (!queue_->complete() && !cancelled_) {
            changed_.wait(lock, [&] { return queue_->next_ready() || pool.finished() || cancelled_; });
            if (!queue_->next_ready()) break;  // the workers ended: nothing more completes
            lock.unlock();
            emit_ready();
            lock.lock();
        }
    }

    // A job of the pool: its interval's frames, then its end recorded
    // (whatever happened), so that the key after it can be handed on.
    void run_interval_job(size_t j) {
        struct Ended {
            SequenceRun& run;
            size_t j;
            ~Ended() { run.interval_ended(j); }
        } ended{*this, j};
        try {
            synthesize_interval_job(j);
        } catch (const Cancelled&) {
        }
    }

    void interval_ended(size_t j) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            queue_->interval_done(plan_.intervals[j].layer, plan_.intervals[j].index, into_key_[j]);
        }
        changed_.notify_all();
        if (!pool_->threaded()) emit_ready();
    }

    void synthesize_interval_job(size_t j) {
        const size_t l = plan_.intervals[j].layer, i = plan_.intervals[j].index;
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
            {int(i), track.keys[i].source, &keys_.prepared[l][i], &keys_.candidates[l][i]},
            {int(i + 1), track.keys[i + 1].source, &keys_.prepared[l][i + 1], &keys_.candidates[l][i + 1]}, reg,
            grid_};
        const uint64_t seed = hash_key({scene_.seed, 0x696e7476u /* "intv" */, l, i});
        PopTracker popping(keys_.prepared[l][i]);
        auto reviewed = [&](FrameSynthesis&& f) {
            const double before = popping.previous_step();
            const double step = popping.step(f);
            LayerFrame lf = inbetween_frame(i, std::move(f));
            lf.review = review_frame(lf.synthesis.review, spec.registration, step, before);
            return lf;
        };
        if (!options_.metrics) {
            synthesize_(interval, times, seed, [&](size_t index, FrameSynthesis&& f) {
                deliver(j, f0 + 1 + long(index), reviewed(std::move(f)));
            });
            return;
        }
        // The temporal metrics need the whole interval: its frames wait for them.
        std::vector<FrameSynthesis> frames;
        synthesize_(interval, times, seed, [&](size_t, FrameSynthesis&& f) { frames.push_back(std::move(f)); });
        const IntervalMetrics measured =
            measure_interval(keys_.prepared[l][i], keys_.prepared[l][i + 1], frames, grid_, scene_.params.density);
        into_key_[j] = measured.into_second_key;
        for (size_t k = 0; k < frames.size(); ++k) {
            LayerFrame lf = reviewed(std::move(frames[k]));
            lf.has_metrics = true;
            lf.metrics = measured.frames[k];
            lf.E_d = measured.density_errors[k];
            deliver(j, f0 + 1 + long(k), std::move(lf));
        }
    }

    // Frite's end marker: the key's own strokes follow the lattice.
    void hold_key(size_t j, const IntervalWarp& reg, const std::vector<double>& times) {
        const LayerKey& key = scene_.layers[plan_.intervals[j].layer].keys[plan_.intervals[j].index];
        held_key_frames(key, plan_.intervals[j].index, reg, times,
                        [&](size_t k, LayerFrame&& lf) { deliver(j, key.frame + 1 + long(k), std::move(lf)); });
    }

    // Job j's layer's finished part of frame f (outside the range: dropped).
    void deliver(size_t j, long f, LayerFrame&& lf) {
        if (pool_->skipped(j)) throw Cancelled{};
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stats_.synthesis_seconds += lf.synthesis.seconds;
            queue_->add(plan_.intervals[j].layer, f, std::move(lf));
            stats_.peak_held_frames = std::max(stats_.peak_held_frames, queue_->held());
        }
        changed_.notify_all();
        if (!pool_->threaded()) emit_ready();
    }

    // Hands on every completed frame, in order (from the calling thread).
    void emit_ready() {
        if (emitting_ || sink_error_) return;  // the sink's own writes do not re-enter
        emitting_ = true;
        while (true) {
            OutputFrame frame;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (!queue_->next_ready()) break;
                frame = queue_->take_next();
            }
            try {
                sink_(std::move(frame));
                if (options_.progress)
                    options_.progress(queue_->taken(), size_t(range_.count()));
            } catch (...) {
                sink_error_ = std::current_exception();
                cancelled_ = true;
                pool_->cancel();
                break;
            }
        }
        emitting_ = false;
    }

    struct Cancelled {};

    const Scene& scene_;
    const RunRequest& options_;
    const FrameSink& sink_;
    const FrameSet range_;
    const IdentityWarp identity_;
    const GridSpec grid_;
    const RunPlan plan_;
    const JobSynthesis synthesize_;
    KeyCandidates keys_;
    SequenceStats stats_;
    std::vector<std::optional<FrameMetrics>> into_key_;  // per interval job, with metrics: the pop into its key
    JobPool* pool_ = nullptr;                             // while the intervals run
    // Guarded by mutex_ (with the stats' synthesis fields).
    std::mutex mutex_;
    std::condition_variable changed_;
    std::optional<OutputFrameQueue> queue_;
    // Set on the calling thread.
    bool emitting_ = false;
    std::atomic<bool> cancelled_{false};  // the sink failed
    std::exception_ptr sink_error_;
};

}  // namespace

SequenceStats run_sequence(const Scene& scene, const RunRequest& options, const FrameSink& sink) {
    validate_scene(scene);
    check_limits(scene, options);
    return SequenceRun(scene, options, sink).run();
}

SequenceResult run_sequence(const Scene& scene, const RunRequest& options) {
    SequenceResult result;
    result.grid = density_grid(scene);
    result.stats = run_sequence(
        scene, options, [&](OutputFrame&& f) { result.frames.push_back(std::move(f)); });
    return result;
}

}  // namespace ib
