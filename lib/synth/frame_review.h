// Stage 9, every run: the signals the review reads of a synthesized frame
// (FrameSynthesis::review; app/review.h turns them into reasons, with the
// thresholds of docs/metrics.md, "Review"). Cheap by design: ink distances
// are asked of every 8th key point against polylines thinned to every 2nd
// point. Read-only: frames are the same without.
#pragma once

#include "density/grid.h"
#include "synth/frame_preparation.h"
#include "synth/frame_synthesis.h"
#include "synth/interval_layout.h"

namespace ib {

// One interval's review (stages 2 and 9). Ghosting is measured on the keys
// warped to t = j / kGhostSamples, j = 0..kGhostSamples, once per interval,
// and read linearly between (an interval of few frames, or with stroke
// visibility, is measured at every frame instead).
class ReviewMeter {
public:
    // `layout` must outlive it.
    ReviewMeter(const IntervalLayout& layout, const GridSpec& grid, size_t frames);
    static constexpr int kGhostSamples = 2;

    // Every ReviewSignals field of `out`, synthesized from `pf`.
    void measure(const PreparedFrame& pf, FrameSynthesis& out) const;

private:
    double ghosting_at(const PreparedFrame& pf) const;

    const IntervalLayout& layout_;
    const GridSpec grid_;  // a copy: small, and no lifetime to keep
    std::vector<double> ghost_samples_;  // empty: measured at every frame
    std::vector<std::vector<size_t>> inked_;  // per part: its inked quads (inked_quads)
};

// The 75th percentile of the distances from every `stride`-th point of each
// key's ink at t (pf.warped_keys) to the other key's ink (capped at
// kInkDistanceCap); 0 when either key shows no ink.
double ghosting_distance(const PreparedFrame& pf, size_t stride);

// part_coverage (synth/frame_diagnostics.h) against `strokes` thinned to
// every 4th point, asking every `stride`-th key point.
std::vector<double> review_part_coverage(const IntervalLayout& layout, const PreparedFrame& pf,
                                         const std::vector<Stroke>& strokes, size_t stride);

// Per part: the quads of its unit's lattice that hold a point of its key
// strokes (either key, each in its own configuration).
std::vector<std::vector<size_t>> inked_quads(const IntervalLayout& layout);

// Inked quads (`inked`, per part) of the lattice at t that are turned over
// or bow-ties, at t or in key 2, while key 1's is not, and the largest area ratio of an inked
// quad against its keys' area interpolated at its part's time.
void lattice_shape_at(const IntervalLayout& layout, const PreparedFrame& pf,
                      const std::vector<std::vector<size_t>>& inked, int& folded, double& stretch);

// Strokes of `out` with a point turning back by more than 150 degrees where
// their key stroke turns by less than 60.
int tangled_strokes(const IntervalLayout& layout, const FrameSynthesis& out);

}  // namespace ib
