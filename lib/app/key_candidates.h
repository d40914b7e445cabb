// Stage one of a run: each needed key's strokes prepared for synthesis and
// their candidates (Sec. 3.1), once per key, shared by its two intervals.
#pragma once

#include <vector>

#include "app/run_plan.h"
#include "app/scene.h"
#include "synth/candidates.h"
#include "synth/synthesis_params.h"

namespace ib {

// The key strokes synthesis works with: zero-length strokes dropped, long
// segments subdivided to `max_segment` px, strokes with visibility split
// into pieces visible in one run each (split_for_visibility; the pieces
// keep the stroke's id).
std::vector<Stroke> prepare_key_strokes(const std::vector<Stroke>& strokes, double max_segment);

// Per layer and key (empty for keys no job needs).
struct KeyCandidates {
    std::vector<std::vector<std::vector<Stroke>>> prepared;
    std::vector<std::vector<std::vector<Candidate>>> candidates;
    size_t candidate_count = 0, key_stroke_count = 0;  // over the keys made
};

// The keys `keys` names, on up to `threads` threads, with `params`'
// candidate and density parameters on the scene's grid. Each stroke's
// candidates are seeded by the scene's seed, its layer, key and stroke id
// alone, so they do not depend on the range or the thread count.
KeyCandidates make_key_candidates(const Scene& scene, const std::vector<RunJob>& keys, const SynthesisParams& params,
                                  int threads);

}  // namespace ib
