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

// The picks, in order. The engine holds the part's D* less the strokes
// already in Ŝ, of lengths `selected_length`; both are updated as the
// selection's contract says. The naive reference stamps D* from scratch
// with `rebuild_target` (the part's key strokes, less the strokes already in Ŝ).
std::vector<int> select_part(const SynthesisParams& params, const SelectionProblem& problem, DensityEngine& engine,
                             double selected_length[2], SynthesisProfile* profile,
                             const std::function<void(DensityMap&)>& rebuild_target = {});

}  // namespace ib
