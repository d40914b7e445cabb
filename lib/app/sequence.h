// The frame loop of a whole scene: candidates per key and layer (once per
// key, shared by its two intervals), then every interval and layer
// synthesized independently (the strategy resets at each key, Sec. 5.3).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/scene.h"
#include "core/diagnostics.h"
#include "io/drawing_json.h"
#include "synth/interval.h"

namespace ib {

// One output frame: a key written verbatim, or an inbetween.
struct OutputFrame {
    FrameInfo info;
    int interval = -1;  // interval index (key frames: the key's index, interval -1)
    Drawing drawing;
    std::vector<FrameSynthesis> layers;  // per layer, inbetweens only
};

struct SequenceStats {
    std::vector<size_t> candidates_per_key;  // all layers together
    double candidate_seconds = 0;            // wall time of candidate generation
    double synthesis_seconds = 0;            // wall time of all intervals
    size_t inbetween_frames = 0;
};

struct SequenceResult {
    std::vector<OutputFrame> frames;  // in frame order
    GridSpec grid;
    SequenceStats stats;
};

struct RunOptions {
    int threads = 1;
    // Called from the calling thread as jobs finish: (done, total).
    std::function<void(size_t, size_t)> progress;
};

// The key strokes synthesis works with: zero-length strokes dropped, long
// segments subdivided to `max_segment` px.
std::vector<Stroke> prepare_key_strokes(const std::vector<Stroke>& strokes, double max_segment);

SequenceResult run_sequence(const Scene& scene, const RunOptions& options, Warnings& warnings);

}  // namespace ib
