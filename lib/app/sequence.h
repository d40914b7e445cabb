// The frame loop of a whole scene: candidates per layer and key (once per
// key, shared by its two intervals), then every layer's intervals
// synthesized independently (the strategy resets at each key, Sec. 5.3).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/key_candidates.h"
#include "app/limits.h"
#include "app/output_frame_queue.h"
#include "app/run_request.h"
#include "app/scene.h"
#include "core/diagnostics.h"
#include "io/frame_info.h"
#include "metrics/interval_metrics.h"
#include "synth/interval.h"

namespace ib {

struct SequenceStats {
    size_t candidates = 0;           // all layers and keys
    size_t key_strokes = 0;
    double candidate_seconds = 0;    // wall time of candidate generation
    double synthesis_seconds = 0;    // synthesis time of all inbetweens (summed over threads)
    size_t inbetween_frames = 0;     // frames with at least one synthesized layer
    // Most layer parts of frames made but not yet handed to the sink at once
    // (1 for a one-layer run without metrics: frames stream).
    size_t peak_held_frames = 0;
    bool gl_backend = false;         // the GL backend ran (else the CPU)
};

struct SequenceResult {
    std::vector<OutputFrame> frames;  // scene.first_frame .. scene.last_frame, within the output range
    GridSpec grid;
    SequenceStats stats;
};

// Receives each output frame, in frame order, on the thread that called
// run_sequence.
using FrameSink = std::function<void(OutputFrame&&)>;

// The frames of scene.output's range, each handed to `sink` as soon as every
// layer's part of it is made: nothing holds the run's frames (with metrics,
// an interval's frames wait until the interval is measured). Only the
// intervals those frames need are synthesized (and, with metrics, the
// interval before a key in the range); every frame is the same as in a run
// over the whole scene. An exception from the sink stops the run and is
// rethrown.
SequenceStats run_sequence(const Scene& scene, const RunRequest& options, const FrameSink& sink);

// The same, with the frames collected.
SequenceResult run_sequence(const Scene& scene, const RunRequest& options);

}  // namespace ib
