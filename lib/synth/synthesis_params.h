// What synthesis is asked to do: which implementation of Algorithm 1, the density, candidate and strategy parameters, the
// selection rule and the key fade (docs/method.md).
#pragma once

#include <optional>
#include <string>

#include "density/grid.h"
#include "synth/candidates.h"
#include "synth/selection.h"
#include "synth/selection_rule.h"
#include "synth/strategy.h"

namespace ib {

// Which implementation of Algorithm 1 runs: the incremental one, or the
// naive reference (full recomputation after every pick; benchmark only).
enum class Selection { Exact, Batched, Naive };

// "exact" | "batched" (the naive reference is for the benchmark only).
std::optional<Selection> parse_selection(const std::string& name);
// "exact" | "batched" | "naive".
const char* selection_name(Selection s);

struct SynthesisParams {
    DensityParams density;
    CandidateParams candidates;
    Strategy strategy;
    Selection selection = Selection::Exact;
    BatchParams batch;  // γ, ω of Algorithm 2
    SelectionRule rule;  // criterion and length budget of Algorithm 1 (exact selection)
    // Near a key, that key's candidates approach their key stroke: a candidate
    // is K + a (S' - K) with a = min(1, d / key_fade), d the time to its key
    // (t for key 1, 1 - t for key 2), so frames meet their keys without a jump
    // (docs/method.md). 0: the paper's fixed candidates.
    double key_fade = 0.25;
    // Also measure the ink diagnostics of every frame (FrameSynthesis::ink_ratio,
    // looseness): read-only, for metrics runs; frames are the same without.
    bool ink_diagnostics = false;
    // Measure the coverage diagnostics (FrameSynthesis::key_coverage,
    // part_coverage, median lengths; stage 9). Only the metrics report reads
    // them, so a run without one skips them; frames are the same without.
    bool diagnostics = true;
    // Measure the review's signals (FrameSynthesis::review, stage 9: every
    // run's frames are reviewed, app/review.h); frames are the same without.
    bool review = true;
};

// The paper's literal method (`--paper`, PaperRules): its criterion and
// budget, fixed candidates, the density filter's level 0, no ink filter, and
// stamps every 2.5 px.
void use_paper_rules(SynthesisParams& p);

// The parameters as synthesis runs them, applied once before a run
// (app/sequence's run_parameters) and overwritten by nothing after:
// - the rule: the given one for exact selection; the paper's for
//   Algorithm 2 and the naive reference, which rank by C and stop at
//   L >= L* (docs/method.md, "Batched synthesis"): `rule` chooses among
//   Algorithm 1's rules only;
// - the ink filter's distance (candidates and β's bound): none for batched
//   selection, whose overlap count relies on the paper's spread candidates.
// synthesize_interval and the stages below it read their parameters as given.
SynthesisParams resolve(SynthesisParams given);

// Batched selection (Algorithm 2) has the paper's rule only: C, stop at
// L >= L*. Why a --coverage or --budget other than "paper" contradicts it.
inline const char* const kBatchedRuleOnly =
    "applies to exact selection only; batched selection (Algorithm 2) ranks by C and stops at L >= L*, the paper's rule";

}  // namespace ib
