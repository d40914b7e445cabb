// Greedy stroke distribution synthesis (paper Sec. 3.3, Algorithm 1).
#pragma once

#include <vector>

#include "density/density_engine.h"
#include "density/density_map.h"
#include "synth/profile_timer.h"
#include "synth/selection_rule.h"
#include "warp/warp.h"

namespace ib {

// A candidate warped to the current frame.
struct FrameCandidate {
    KeySide side = KeySide::First;
    int key_stroke = -1;  // index of its key stroke on its side (one-per-key-stroke rule)
    std::vector<Vec2> points;
    double length = 0;  // L(S') at this frame
    // Under the share criterion the score C / C_0 is multiplied by this
    // (SelectionRule::consensus): 1 where the other key drew ink too.
    double weight = 1;
};

// Targets of one frame: L* = (1-t) L(S1) + t L(S2) and the ratio
// L*_{1/2} = (1-t) L(S1) / (t L(S2)), kept as its two factors so that t = 0
// and t = 1 need no division.
struct SelectionTargets {
    double t = 0;
    double key_length[2] = {0, 0};  // L(S1), L(S2): warped key strokes at t
    double L_star() const { return (1 - t) * key_length[0] + t * key_length[1]; }
    // Algorithm 1 line 6: L(Ŝ1) <= L*_{1/2} L(Ŝ2), i.e.
    // t L(S2) L(Ŝ1) <= (1-t) L(S1) L(Ŝ2). On a tie (both sides empty, or
    // t = 0 or 1 with one side empty) the side with the larger target share,
    // (1-t) L(S1) against t L(S2), is picked (docs/method.md, "Selection rule").
    KeySide side_to_pick(const double selected_length[2]) const {
        const double lhs = t * key_length[1] * selected_length[0];
        const double rhs = (1 - t) * key_length[0] * selected_length[1];
        if (lhs != rhs) return lhs < rhs ? KeySide::First : KeySide::Second;
        return (1 - t) * key_length[0] >= t * key_length[1] ? KeySide::First : KeySide::Second;
    }
    // Each side's share of L*: (1-t) L(S1) and t L(S2).
    double side_target(int k) const { return k == 0 ? (1 - t) * key_length[0] : t * key_length[1]; }
    // The balanced budget's side: the larger deficit target - selected (ties: first).
    KeySide side_with_deficit(const double selected_length[2]) const {
        return side_target(0) - selected_length[0] >= side_target(1) - selected_length[1] ? KeySide::First
                                                                                           : KeySide::Second;
    }
    KeySide side_for(LengthBudget budget, const double selected_length[2]) const {
        return budget == LengthBudget::Paper ? side_to_pick(selected_length) : side_with_deficit(selected_length);
    }
};

// One part's selection problem at one frame: the candidates warped to t,
// which of them may be picked (eligible[i] != 0) and the length targets.
struct SelectionProblem {
    const std::vector<FrameCandidate>& candidates;
    const std::vector<char>& eligible;
    const SelectionTargets& targets;
};

// Algorithm 1 from a given start: the engine's D* has the strokes already in
// Ŝ subtracted, `selected_length` is L(Ŝ1), L(Ŝ2) of those strokes.
// Picks, among candidates with eligible[i] != 0, the arg-max of the covered
// density C(S') = sum_i D*(x'_i) on the side chosen by the length ratio, adds
// it to Ŝ, subtracts D_Ŝ from D*, and repeats until L(Ŝ) >= L* or the chosen
// side has no candidate with C > 0 left. Returns the picks in order;
// The engine's D* and `selected_length` are updated.
//
// The arg-max is kept lazily (scores as last computed bound the scores now,
// since C only falls), and C is summed from D* for the candidates it has to
// look at again (DensityEngine::lazy_coverage).
//
// `rule` changes the arg-max score and the budget (SelectionRule); with
// CoverageCriterion::Share, picking a candidate removes the other candidates
// of its key stroke for this frame, and with both Share and the balanced
// budget a last pass swaps picks for siblings of another length where that
// brings L(Ŝ) closer to L* (whole strokes rarely add up to L* exactly).
std::vector<int> select_strokes(const SelectionProblem& problem, DensityEngine& engine, double selected_length[2],
                                SynthesisProfile* profile = nullptr, const SelectionRule& rule = {});

// Algorithm 1 line 7: the arg-max of C(S') over candidates of `side` with
// available[i] != 0 (the first on ties); -1 if there is none.
int arg_max_coverage(const std::vector<FrameCandidate>& candidates, const std::vector<char>& available,
                     const std::vector<double>& covered, KeySide side);

// Algorithm 2 (Appendix A): picks in batches without updating D* and C
// inside a batch. A candidate joins the batch when the number of strokes
// already in the batch (same side) whose axis-aligned bounding boxes overlap
// its own is below γ C̄(S'), where C̄(S') = σ√(2π) C(S') / |S'| is its
// covered density expressed as the mean number of target strokes along it
// (the paper compares the count with γ C(S') in its GPU's density units;
// docs/method.md). A batch ends when its length reaches ω L* or Ŝ reaches
// L*; then D* and C are updated for the whole batch.
struct BatchParams {
    double gamma = 0.5;   // γ
    double omega = 0.25;  // ω
};
std::vector<int> select_strokes_batched(const SelectionProblem& problem, const DensityParams& params,
                                        const BatchParams& batch, DensityEngine& engine, double selected_length[2],
                                        SynthesisProfile* profile = nullptr);

}  // namespace ib
