#include "synth/part_selection.h"

#include "core/error.h"

namespace ib {

std::vector<int> select_part(const SynthesisParams& params, const SelectionProblem& problem, DensityEngine& engine,
                             double selected_length[2], SynthesisProfile* profile) {
    switch (params.selection) {
        case Selection::Exact: return select_strokes(problem, engine, selected_length, profile, params.rule);
        case Selection::Batched:
            return select_strokes_batched(problem, params.density, params.batch, engine, selected_length, profile);
        case Selection::Naive: break;
    }
    throw Error(ErrorKind::Internal, "select_part: the naive reference runs through select_part_naive");
}

}  // namespace ib
