// Stage 6: the selection a frame's part runs, as SynthesisParams::selection
// names it: Algorithm 1 (select_strokes), Algorithm 2
// (select_strokes_batched) or the naive reference (select_strokes_naive).
#pragma once

#include <functional>
#include <vector>

#include "density/density_engine.h"
#include "synth/profile_timer.h"
#include "synth/selection.h"
#include "synth/synthesis_params.h"

namespace ib {

// One part's selection problem at one frame: the engine holds its D* less
// the strokes already in Ŝ, of lengths `selected_length`.
struct PartSelection {
    const std::vector<FrameCandidate>& candidates;
    const std::vector<char>& eligible;
    const SelectionTargets& targets;
    // The naive reference only: D* stamped from scratch (the part's key
    // strokes, less the strokes already in Ŝ).
    std::function<void(DensityMap&)> rebuild_target;
};

// The picks, in order; the engine's D* and `selected_length` are updated
// as the selection's contract says.
std::vector<int> select_part(const SynthesisParams& params, const PartSelection& selection, DensityEngine& engine,
                             double selected_length[2], SynthesisProfile* profile);

}  // namespace ib
