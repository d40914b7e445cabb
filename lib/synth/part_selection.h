// Stage 6: the selection a frame's part runs, as SynthesisParams::selection
// names it: Algorithm 1 (select_strokes) or Algorithm 2
// (select_strokes_batched). The benchmark's naive reference runs beside it
// (select_part_naive, synth/naive_selection.h), not through it.
#pragma once

#include <vector>

#include "density/density_engine.h"
#include "synth/profile_timer.h"
#include "synth/selection.h"
#include "synth/synthesis_params.h"

namespace ib {

// The picks, in order. The engine holds the part's D* less the strokes
// already in Ŝ, of lengths `selected_length`; both are updated as the
// selection's contract says. `params.selection` is Exact or Batched.
std::vector<int> select_part(const SynthesisParams& params, const SelectionProblem& problem, DensityEngine& engine,
                             double selected_length[2], SynthesisProfile* profile);

}  // namespace ib
