// Stage 9: what the metrics report reads of a synthesized frame besides its
// strokes (docs/metrics.md). Read-only: frames are the same without.
#pragma once

#include "synth/frame_preparation.h"
#include "synth/frame_synthesis.h"
#include "synth/interval_layout.h"
#include "synth/synthesis_params.h"

namespace ib {

// The diagnostics `params` asks for (SynthesisParams::diagnostics,
// ink_diagnostics) of `out`, synthesized from `pf`.
void measure_diagnostics(const IntervalLayout& layout, const SynthesisParams& params, const PreparedFrame& pf,
                         FrameSynthesis& out);

class SegmentIndex;

// Per part: the share of its key points at t (every `stride`-th, weighted by
// 1 - t and t) that `index` (the frame's strokes) finds within its radius;
// 1 for a part one of whose keys shows nothing at t by its visibility. With
// `overall`, the same share over all parts.
std::vector<double> part_coverage(const IntervalLayout& layout, const PreparedFrame& pf, const SegmentIndex& index,
                                  size_t stride, double* overall = nullptr);

// Key coverage (weighted by 1 - t and t) overall and per part, and the
// frame's median stroke length against the keys'.
void measure_coverage(const IntervalLayout& layout, const PreparedFrame& pf, FrameSynthesis& out);

// The frame's rendered ink against its keys' (each warped to t, interpolated
// by t), and how far its ink lies from theirs: the mean distance of its ink
// to the nearest ink of either key at t, over the keys' own mean distance
// to each other (both ways): 0 when every stroke lies on key ink, 1 when the
// frame's ink is as far from the keys' as the keys are from each other.
void measure_ink(const IntervalLayout& layout, const PreparedFrame& pf, FrameSynthesis& out);

}  // namespace ib
