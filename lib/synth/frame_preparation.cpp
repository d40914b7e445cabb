#include "synth/frame_preparation.h"

#include <algorithm>

#include "synth/consensus.h"
#include "synth/key_embedding.h"

namespace ib {

namespace {

// A visible part shorter than this (px) is not shown: the first sliver of
// a growing stroke would be a dot.
constexpr double kMinShownLength = 2.0;

std::vector<Vec2> cut_shown(const std::vector<Vec2>& points, const VisibleRun& run) {
    std::vector<Vec2> cut = cut_to_run(points, run);
    if (arc_length(cut) < kMinShownLength) cut.clear();
    return cut;
}

}  // namespace

Stroke key_stroke_at(const IntervalLayout& layout, const PreparedFrame& pf, int side, size_t i) {
    return shown_stroke(layout.key_strokes(side)[i], pf.warped_keys[side][i],
                        pf.runs[side].empty() ? VisibleRun{} : pf.runs[side][i]);
}

FramePreparation::FramePreparation(const IntervalLayout& layout, const SynthesisParams& params,
                                   SynthesisProfile* profile, size_t frames)
    : layout_(layout), params_(params), profile_(profile), consensus_weight_(consensus_weights(layout, params.rule)) {
    if (params.rule.budget != LengthBudget::Ink) return;
    PhaseTimer timer(profile);
    ink_budget_ = std::make_unique<InkBudget>(layout, frames);
    timer.charge(&SynthesisProfile::key_ink);  // a long interval's sampled I* (stage 2)
}

// The key fade: near a key, its candidates approach their key stroke
// (SynthesisParams::key_fade).
double FramePreparation::fade(int side, double t) const {
    if (!(params_.key_fade > 0)) return 1.0;
    const double d = side == 0 ? t : 1 - t;
    return std::min(1.0, d / params_.key_fade);
}

void FramePreparation::prepare(double t, PreparedFrame& pf, CpuDensityEngine* stamper, InkCanvas& ink_canvas,
                               Candidates candidates) const {
    PhaseTimer timer(profile_);
    pf.t = t;
    pf.warp = layout_.warp().at(t);
    pf.part_t.resize(layout_.parts().size());
    for (size_t p = 0; p < pf.part_t.size(); ++p) pf.part_t[p] = layout_.part_time(p, t);
    for (int k = 0; k < 2; ++k) warp_embedded(*pf.warp, layout_.key(k).stroke_embeddings, pf.warped_keys[k]);
    cut_keys_to_visible(pf);
    for (int k = 0; k < 2; ++k) {
        pf.warped_key_length[k].resize(pf.warped_keys[k].size());
        for (size_t i = 0; i < pf.warped_keys[k].size(); ++i)
            pf.warped_key_length[k][i] = arc_length(pf.warped_keys[k][i]);
    }
    warp_candidates(pf, candidates);
    timer.charge(&SynthesisProfile::warping);
    pf.key_ink.clear();
    if (ink_budget_) pf.key_ink = ink_budget_->key_ink(t, pf.warped_keys, ink_canvas, pf.runs);
    timer.charge(&SynthesisProfile::key_ink);
    pf.parts.clear();
    if (!stamper) return;
    pf.parts.resize(layout_.parts().size());
    for (size_t p = 0; p < pf.parts.size(); ++p) {
        stamp_part(p, pf, *stamper, pf.parts[p].targets);
        stamper->read(pf.parts[p].target, pf.parts[p].attribute);
    }
}

// Stroke visibility at t: each key stroke's run, and the warped key strokes
// cut to it (nothing to do, and no runs, for an interval without).
void FramePreparation::cut_keys_to_visible(PreparedFrame& pf) const {
    for (int k = 0; k < 2; ++k) {
        pf.runs[k].clear();
        if (!layout_.has_visibility()) continue;
        pf.runs[k].resize(pf.warped_keys[k].size());
        for (size_t i = 0; i < pf.runs[k].size(); ++i) {
            pf.runs[k][i] = visible_run(layout_.thresholds(k, i), pf.t);
            if (!pf.runs[k][i].whole) pf.warped_keys[k][i] = cut_shown(pf.warped_keys[k][i], pf.runs[k][i]);
        }
    }
}

// Stage 3: the candidates warped to t (S_k(t), Sec. 3.2), faded towards
// their warped key stroke near their key, with their consensus weight.
void FramePreparation::warp_candidates(PreparedFrame& pf, Candidates which) const {
    pf.cands.resize(layout_.candidate_count());
    pf.warped.assign(pf.cands.size(), 0);
    for (size_t g = 0; g < pf.cands.size(); ++g) {
        const int side = layout_.side_of(g);
        FrameCandidate& fc = pf.cands[g];
        fc.side = KeySide(side);
        fc.key_stroke = layout_.candidate(g).key_stroke_index;
        fc.weight = consensus_weight_[size_t(side)][size_t(fc.key_stroke)];
        if (which == Candidates::All) warp_candidate(pf, g);
    }
}

void FramePreparation::warp_candidate(PreparedFrame& pf, size_t g) const {
    if (pf.warped[g]) return;
    FrameCandidate& fc = pf.cands[g];
    const int side = int(fc.side);
    pf.warp->apply(layout_.embedding_of(g), fc.points);
    // Cut as its key stroke is (and before the fade, which pairs its points
    // with the cut key stroke's: the cut interpolates both alike).
    if (!pf.runs[side].empty() && !pf.runs[side][size_t(fc.key_stroke)].whole)
        fc.points = cut_shown(fc.points, pf.runs[side][size_t(fc.key_stroke)]);
    const double a = fade(side, pf.part_t[layout_.part_of(g)]);  // at its part's own time
    if (a < 1) {
        const std::vector<Vec2>& key = pf.warped_keys[side][size_t(fc.key_stroke)];
        for (size_t i = 0; i < fc.points.size() && i < key.size(); ++i)
            fc.points[i] = key[i] + a * (fc.points[i] - key[i]);
    }
    fc.length = arc_length(fc.points);
    pf.warped[g] = 1;
}

void FramePreparation::stamp_part(size_t p, const PreparedFrame& pf, DensityEngine& engine,
                                  SelectionTargets& targets) const {
    const Part& part = layout_.parts()[p];
    engine.clear();
    targets.t = pf.part_t[p];
    for (int k = 0; k < 2; ++k) {
        const double weight = k == 0 ? 1 - targets.t : targets.t;
        for (size_t i : part.strokes[k]) {
            targets.key_length[k] += pf.warped_key_length[k][i];
            if (weight > 0 && pf.warped_keys[k][i].size() >= 2)  // a hidden stroke has no points
                engine.stamp(pf.warped_keys[k][i], weight, layout_.key_strokes(k)[i].thickness);
        }
    }
}

}  // namespace ib
