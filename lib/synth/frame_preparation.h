// What frame t needs that does not depend on the frames before it (stages 3
// and 4): key strokes and candidates warped to t, the keys' ink I*, and each
// part's D*, A* and length targets. History-free, so frames may be prepared
// ahead on another thread while the one before is synthesized.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "density/density_engine.h"
#include "geom/visibility.h"
#include "synth/ink_budget.h"
#include "synth/interval_layout.h"
#include "synth/profile_timer.h"
#include "synth/selection.h"
#include "synth/synthesis_params.h"

namespace ib {

struct PreparedFrame {
    double t = 0;
    // With the key fade, by global id. The points and length of cands[g] are
    // those at t where warped[g]; the others are left from an earlier frame.
    std::vector<FrameCandidate> cands;
    std::vector<char> warped;
    // The warp at t: where it alone places the candidates (the reference
    // flow of the strokes emitted, Sec. 4.2).
    std::shared_ptr<const FrameWarp> warp;
    // The key strokes at t: warped, and cut to what is visible (`runs`).
    std::vector<std::vector<Vec2>> warped_keys[2];
    std::vector<double> warped_key_length[2];  // L of each warped key stroke
    // Per side and key stroke, what is visible at t (geom/visibility.h);
    // empty when no stroke of the interval has visibility. A candidate is
    // cut to its key stroke's run (they share point indices).
    std::vector<VisibleRun> runs[2];
    std::vector<double> part_t;  // each part's own time at t (IntervalLayout::part_time)
    struct PartTarget {
        DensityMap target, attribute;
        SelectionTargets targets;
    };
    std::vector<PartTarget> parts;  // empty: stamped on the frame's engine in stage 4
    std::vector<double> key_ink;    // per part: I* (the ink budget; empty without)
};

// Key stroke `i` of `side` as frame `pf` shows it: warped, and cut with its
// pressure to what is visible.
Stroke key_stroke_at(const IntervalLayout& layout, const PreparedFrame& pf, int side, size_t i);

class FramePreparation {
public:
    // With the ink budget (LengthBudget::Ink) it measures I* too, for an
    // interval of `frames` frames (InkBudget). `profile` may be null;
    // `layout`, `params` and `profile` must outlive this.
    FramePreparation(const IntervalLayout& layout, const SynthesisParams& params, SynthesisProfile* profile,
                     size_t frames = 0);

    const IntervalLayout& layout() const { return layout_; }
    const SynthesisParams& params() const { return params_; }
    // Null unless the length budget is LengthBudget::Ink.
    const InkBudget* ink_budget() const { return ink_budget_.get(); }

    // Which candidates stage 3 warps: every one, or none until
    // warp_candidate asks (on one thread, where a frame warps only those it
    // may keep or pick: about half, beside the strategy's kept strokes and
    // their siblings).
    enum class Candidates { All, OnDemand };
    // Stage 3 and, with `stamper`, stage 4 for every part: frame t into `pf`.
    // Reads only what the constructor set, so it may run on another thread,
    // with its own `ink_canvas` (where I* is rendered; its memory is reused).
    void prepare(double t, PreparedFrame& pf, CpuDensityEngine* stamper, InkCanvas& ink_canvas,
                 Candidates candidates = Candidates::All) const;
    // Candidate g warped to pf.t (S_k(t)), unless it is already: the same
    // points and length whenever it is called.
    void warp_candidate(PreparedFrame& pf, size_t g) const;

    // Stage 4: a part's D* = (1 - t) D1(t) + t D2(t) from its warped key
    // strokes (Sec. 3.2), stamped on `engine` with weights 1 - t and t (the
    // maps are linear in the stamps), the thickness map A* likewise; L(S1),
    // L(S2) of the part give L* and L*_{1/2}.
    void stamp_part(size_t part, const PreparedFrame& pf, DensityEngine& engine, SelectionTargets& targets) const;

private:
    double fade(int side, double t) const;
    void cut_keys_to_visible(PreparedFrame& pf) const;
    void warp_candidates(PreparedFrame& pf, Candidates which) const;

    const IntervalLayout& layout_;
    const SynthesisParams& params_;
    std::unique_ptr<InkBudget> ink_budget_;
    SynthesisProfile* profile_;
    std::array<std::vector<double>, 2> consensus_weight_;  // per side and key stroke
};

}  // namespace ib
