// The last stage of a run: layers' finished parts of frames held until
// every layer of a frame has its part, then handed on as whole output
// frames in frame order, while later frames are still being made.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "app/frame_range.h"
#include "app/key_candidates.h"
#include "app/review.h"
#include "app/scene.h"
#include "io/frame_info.h"
#include "metrics/temporal_metrics.h"
#include "synth/frame_synthesis.h"

namespace ib {

// What a layer shows at a frame.
enum class LayerState {
    None,        // outside the layer's keys: empty
    Key,         // one of its keys, verbatim
    Inbetween,   // synthesized
    Hold,        // the key before an end marker, warped (Frite)
};

struct LayerFrame {
    LayerState state = LayerState::None;
    int interval = -1;         // index of the layer's interval (Inbetween, Hold)
    FrameSynthesis synthesis;  // Inbetween only
    bool has_metrics = false;  // Inbetween, and a Key that ends a synthesized interval, when RunRequest::metrics
    FrameMetrics metrics;      // at a Key: E_f and E_p of the step from the last inbetween into it
    double E_d = 0;
    double key_median_length = 0;  // Key with metrics: median length of its strokes
    std::optional<RegistrationFit> registration;  // with metrics: the interval's automatic registration, as used
    Review review;  // Inbetween: its reasons (app/review.h)
};

// One output frame.
struct OutputFrame {
    FrameInfo info;
    Drawing drawing;                // a layer per scene layer
    std::vector<LayerFrame> layers;
    bool reviewed = false;  // some layer shows an inbetween
    Review review;          // its layers' reasons, merged (also in info)
};

// Not thread-safe: a threaded run guards it with a lock of its own.
class OutputFrameQueue {
public:
    // The frames of `frames`, in order; key frames read their keys' prepared strokes
    // from `keys`. With metrics, a key that ends a synthesized interval waits
    // for that interval's pop into it (interval_done). Both must outlive it.
    OutputFrameQueue(const Scene& scene, const FrameSet& frames, const KeyCandidates& keys, bool metrics);

    // Layer l's part of frame f, made by its interval (outside the set: dropped).
    void add(size_t l, long f, LayerFrame&& part);
    // Layer l's interval i has ended; with metrics, `into_key` is the pop into its second key.
    void interval_done(size_t l, size_t i, const std::optional<FrameMetrics>& into_key);

    // Whether the next frame in order has every layer's part.
    bool next_ready() const;
    // The next frame, assembled (next_ready() must hold).
    OutputFrame take_next();
    size_t taken() const { return taken_; }  // frames handed on
    bool complete() const { return !next_; }
    size_t held() const { return held_; }  // layer parts waiting
    size_t inbetween_frames() const { return inbetween_frames_; }

private:
    // Where layer l's part of frame f comes from.
    struct Source {
        LayerState state = LayerState::None;
        size_t key = 0;  // Key: the key; Inbetween / Hold: the interval's first key
    };
    struct Ended {
        bool done = false;
        FrameMetrics into_key;
    };
    Source layer_source(size_t l, long f) const;
    bool key_waits_for_metrics(size_t l, size_t k) const;
    LayerFrame layer_frame(size_t l, long f, LayerFrameInfo& info, Layer& layer);
    LayerFrame key_frame(size_t l, size_t k) const;

    const Scene& scene_;
    const FrameSet frames_;
    const KeyCandidates& keys_;
    const bool metrics_;
    std::vector<std::map<long, LayerFrame>> pending_;  // per layer
    std::vector<std::vector<Ended>> ended_;            // per layer and interval
    std::optional<long> next_;  // none: complete
    size_t taken_ = 0, held_ = 0, inbetween_frames_ = 0;
};

}  // namespace ib
