#include "synth/part_selection.h"

#include "synth/naive_selection.h"

namespace ib {

std::vector<int> select_part(const SynthesisParams& params, const PartSelection& s, DensityEngine& engine,
                             double selected_length[2], SynthesisProfile* profile) {
    switch (params.selection) {
        case Selection::Exact:
            return select_strokes(s.candidates, s.eligible, s.targets, engine, selected_length, profile, params.rule);
        case Selection::Batched:
            return select_strokes_batched(s.candidates, s.eligible, s.targets, params.density, params.batch, engine,
                                          selected_length, profile);
        case Selection::Naive: break;
    }
    DensityMap target, attribute;
    engine.read(target, attribute);
    return select_strokes_naive(s.candidates, s.eligible, s.targets, params.density, target, selected_length, profile,
                                s.rebuild_target);
}

}  // namespace ib
