#include "synth/part_selection.h"

#include "synth/naive_selection.h"

namespace ib {

std::vector<int> select_part(const SynthesisParams& params, const SelectionProblem& problem, DensityEngine& engine,
                             double selected_length[2], SynthesisProfile* profile,
                             const std::function<void(DensityMap&)>& rebuild_target) {
    switch (params.selection) {
        case Selection::Exact: return select_strokes(problem, engine, selected_length, profile, params.rule);
        case Selection::Batched:
            return select_strokes_batched(problem, params.density, params.batch, engine, selected_length, profile);
        case Selection::Naive: break;
    }
    DensityMap target, attribute;
    engine.read(target, attribute);
    return select_strokes_naive(problem, params.density, target, selected_length, profile, rebuild_target);
}

}  // namespace ib
