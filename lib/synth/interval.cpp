#include "synth/interval.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <future>
#include <limits>

#include "core/error.h"
#include "core/rng.h"
#include "geom/ink.h"
#include "geom/proximity.h"
#include "synth/key_embedding.h"
#include "synth/profile_timer.h"

namespace ib {

namespace {

// Under the balanced budget, kept strokes of a key may exceed that key's share
// of L* by this share of L* before they are let go (a little slack keeps
// Δa's lifetimes; none would release strokes every frame as the share shrinks).
constexpr double kKeptSlack = 0.1;

// The ink budget (LengthBudget::Ink): a part's rendered ink may differ from
// its keys' interpolated ink I* by this share before its widths are scaled;
// at most kInkRounds corrections, the factor within [1 / kInkGrowth,
// kInkGrowth] (docs/method.md, "The ink budget").
constexpr double kInkSlack = 0.03;
constexpr int kInkRounds = 2;
constexpr double kInkGrowth = 1.1;
// The ink budget renders on pixels of 2 px: a quarter of the work, and the
// keys' ink and the frame's are measured alike ...
constexpr double kInkBudgetScale = 0.5;
// ... on strokes whose points within 0.1 of those pixels of the line through
// their neighbours are dropped (fewer segments to rasterize).
constexpr double kInkTolerance = 0.1;

// β's perturbation L scaled down, when needed, so that the stroke's points
// move `max_mean` px on average at most: under the ink filter a kept stroke's
// jitter may not take it further off the ink than a candidate may lie
// (docs/method.md, "Tight inbetweens"). Infinity: L as drawn (the paper's).
void bound_perturbation(const std::vector<Vec2>& points, double max_mean, double L[4]) {
    if (!(max_mean < std::numeric_limits<double>::infinity()) || points.empty()) return;
    const Vec2 xm = points[points.size() / 2];
    double moved = 0;
    for (const Vec2& x : points) {
        const Vec2 d = x - xm;
        moved += glm::length(Vec2(L[0] * d.x + L[1] * d.y, L[2] * d.x + L[3] * d.y));
    }
    moved /= double(points.size());
    if (moved <= max_mean) return;
    for (int i = 0; i < 4; ++i) L[i] *= max_mean / moved;
}

// A candidate's state across the frames of the interval (Sec. 3.4).
struct History {
    bool present = false;            // selected at the previous frame
    int last_present = INT_MIN / 2;  // last frame index it was selected at
    int forced_until = -1;           // kept (Δa) through this frame index
};

// One key of the interval, embedded in the warp once.
struct SideData {
    const KeyLayerInput* key = nullptr;
    std::vector<Embedding> stroke_embeddings;
    std::vector<Embedding> candidate_embeddings;
};

// Key strokes that follow one warp unit, and their candidates (global ids:
// key 1's candidates first, then key 2's).
struct Part {
    int unit = -1;
    std::vector<size_t> strokes[2];
    std::vector<size_t> candidates;
    double ink_scale = 1;  // the ink budget's pixel size for the part (hostile widths: larger)
};

// Stage 1 (once per interval): key strokes and candidates embedded in the warp.
SideData embed_side(const KeyLayerInput& key, KeySide side, const IntervalWarp& reg) {
    SideData d;
    d.key = &key;
    d.stroke_embeddings = embed_key_strokes(reg, side, *key.strokes, key.source);
    // Candidates are embedded like their key strokes, in the same unit.
    for (const Candidate& c : *key.candidates)
        d.candidate_embeddings.push_back(
            reg.warp->embed(side, c.points, d.stroke_embeddings[size_t(c.key_stroke_index)].unit));
    return d;
}

// Stage 2 (once per interval): the parts, in increasing unit order.
std::vector<Part> make_parts(const SideData sides[2]) {
    std::vector<Part> parts;
    auto part_of = [&](int unit) -> Part& {
        for (Part& p : parts)
            if (p.unit == unit) return p;
        auto it = std::lower_bound(parts.begin(), parts.end(), unit, [](const Part& p, int u) { return p.unit < u; });
        Part fresh;
        fresh.unit = unit;
        return *parts.insert(it, std::move(fresh));
    };
    for (int k = 0; k < 2; ++k)
        for (size_t i = 0; i < sides[k].stroke_embeddings.size(); ++i)
            part_of(sides[k].stroke_embeddings[i].unit).strokes[k].push_back(i);
    size_t g = 0;
    for (int k = 0; k < 2; ++k)
        for (const Candidate& c : *sides[k].key->candidates) {
            part_of(sides[k].stroke_embeddings[size_t(c.key_stroke_index)].unit).candidates.push_back(g);
            ++g;
        }
    return parts;
}

// What frame t needs that does not depend on the frames before it: key
// strokes and candidates warped to t (stage 3) and, when frames are prepared
// ahead on another thread, each part's D*, A* and length targets (stage 4).
struct PreparedFrame {
    double t = 0;
    std::vector<FrameCandidate> cands;              // with the key fade
    // The warp at t: where it alone places the candidates (the reference
    // flow of the strokes emitted, Sec. 4.2).
    std::shared_ptr<const FrameWarp> warp;
    std::vector<std::vector<Vec2>> warped_keys[2];
    std::vector<double> warped_key_length[2];       // L of each warped key stroke
    struct PartTarget {
        DensityMap target, attribute;
        SelectionTargets targets;
    };
    std::vector<PartTarget> parts;                  // empty: stamped on the engine in stage 4
    std::vector<double> key_ink;                    // per part: I* (the ink budget)
};

// The frame loop of one interval, stage by stage.
class IntervalSynthesis {
public:
    IntervalSynthesis(const KeyLayerInput& first, const KeyLayerInput& second, const IntervalWarp& reg,
                      const SynthesisParams& params, uint64_t seed, DensityEngine& engine, SynthesisProfile* profile)
        : params_(params), seed_(seed), engine_(engine), profile_(profile), warp_(*reg.warp) {
        sides_[0] = embed_side(first, KeySide::First, reg);
        sides_[1] = embed_side(second, KeySide::Second, reg);
        parts_ = make_parts(sides_);
        for (size_t g = 0, k = 0; k < 2; ++k) {
            candidates_of_key_stroke_[k].resize(sides_[k].key->strokes->size());
            for (const Candidate& c : *sides_[k].key->candidates)
                candidates_of_key_stroke_[k][size_t(c.key_stroke_index)].push_back(g++);
        }
        n0_ = first.candidates->size();
        const size_t n = n0_ + second.candidates->size();
        history_.resize(n);
        for (int k = 0; k < 2; ++k) key_history_[k].resize(sides_[k].key->strokes->size());
        consensus_weights();
        // The warp at the previous frame, for the reference flow.
        previous_warp_ = warp_.at(0.0);
        if (params.rule.budget == LengthBudget::Ink) choose_ink_scales();
    }

    // Stages 3 (and 4 with `stamper`): frame t's history-free work, into
    // `pf`. Reads only what the constructor set, so it may run on another
    // thread while frame() works on the previous frame.
    void prepare(double t, PreparedFrame& pf, CpuDensityEngine* stamper) const;
    // Stages 4-8 on a prepared frame; frames in order.
    FrameSynthesis frame(int fi, const PreparedFrame& pf);
    // Stage 9 on a synthesized frame (reads only `pf` and the constructor's
    // state, so it may run on another thread).
    void measure_diagnostics(const PreparedFrame& pf, FrameSynthesis& out) const;
    // Stage 9's coverage diagnostics (SynthesisParams::diagnostics).
    void measure_coverage(const PreparedFrame& pf, FrameSynthesis& out) const;
    // Stage 9's ink diagnostics (SynthesisParams::ink_diagnostics).
    void measure_ink(const PreparedFrame& pf, FrameSynthesis& out) const;

private:
    const Candidate& candidate_of(size_t g) const {
        return g < n0_ ? (*sides_[0].key->candidates)[g] : (*sides_[1].key->candidates)[g - n0_];
    }
    int side_of(size_t g) const { return g < n0_ ? 0 : 1; }
    const Stroke& key_stroke_of(size_t g) const {
        return (*sides_[side_of(g)].key->strokes)[size_t(candidate_of(g).key_stroke_index)];
    }
    double fade(int side, double t) const;
    void stamp_part(const Part& part, const PreparedFrame& pf, DensityEngine& engine, SelectionTargets& targets) const;
    void stamp_target(size_t part, FrameSynthesis& out, SelectionTargets& targets);
    void keep_strokes(const Part& part, int fi, const SelectionTargets& targets, std::vector<char>& eligible,
                      double selected[2]);
    std::vector<int> select(const Part& part, const std::vector<char>& eligible, const SelectionTargets& targets,
                            double selected[2]);
    void emit(size_t g, const std::vector<Vec2>& pts, bool kept, FrameSynthesis& out) const;
    void choose_ink_scales();
    void measure_key_ink(PreparedFrame& pf) const;
    void match_ink(size_t p, size_t first, FrameSynthesis& out) const;
    void exclude_with_siblings(size_t g, std::vector<char>& eligible) const;
    void update_histories(int fi, const std::vector<char>& now);


    const SynthesisParams& params_;
    uint64_t seed_;
    DensityEngine& engine_;
    SynthesisProfile* profile_;
    const Warp& warp_;
    SideData sides_[2];
    std::vector<Part> parts_;
    size_t n0_ = 0;
    std::vector<History> history_;
    // Under the share criterion a key stroke is the unit the strategy tracks
    // (its candidates take turns): Δd keeps a key stroke away once none of
    // its candidates is shown.
    std::vector<History> key_history_[2];
    // The frame being synthesized (frame() only).
    const PreparedFrame* now_ = nullptr;
    // The warp at the previous frame: the reference flow is the contour's
    // motion (no key fade).
    std::shared_ptr<const FrameWarp> previous_warp_;
    std::vector<std::vector<size_t>> candidates_of_key_stroke_[2];
    bool ink_budget_ = false;  // LengthBudget::Ink, once the parts' ink scales are chosen  // per side and key stroke: candidate ids
    // Per side and key stroke: its candidates' weight in the share score,
    // from how close it lies to the other key's ink (consensus_weights).
    std::vector<double> consensus_weight_[2];
    void consensus_weights();
    // Per frame and part: D* before synthesis and A*, read for thickness
    // (stamped here, or the prepared frame's).
    DensityMap own_target_, own_attribute_;
    const DensityMap* initial_target_ = &own_target_;
    const DensityMap* attribute_ = &own_attribute_;
    // Per part: strokes kept by the strategy (Δa), as perturbed by β.
    std::vector<std::vector<Vec2>> kept_points_;
    std::vector<size_t> kept_ids_;
};

// Once per interval: each key stroke's mean distance to the other key's ink,
// both warped to the middle of the interval, turned into a weight
// 1 / (1 + (d / scale)²), at least `floor`: strokes where both keys drew
// ink are ranked first, so a middle frame's strokes gather where the keys
// agree (docs/method.md, "Tight inbetweens").
void IntervalSynthesis::consensus_weights() {
    const double scale = params_.rule.consensus, floor = params_.rule.consensus_floor;
    for (int k = 0; k < 2; ++k) consensus_weight_[k].assign(sides_[k].key->strokes->size(), 1.0);
    if (!(scale > 0) || params_.rule.criterion != CoverageCriterion::Share) return;
    const std::unique_ptr<FrameWarp> middle = warp_.at(0.5);
    std::vector<std::vector<Vec2>> warped[2];
    std::vector<const std::vector<Vec2>*> lines[2];
    for (int k = 0; k < 2; ++k) {
        warp_embedded(*middle, sides_[k].stroke_embeddings, warped[k]);
        for (const auto& w : warped[k]) lines[k].push_back(&w);
    }
    for (int k = 0; k < 2; ++k) {
        const SegmentIndex other(lines[1 - k], kInkDistanceCap, 4.0);
        for (size_t i = 0; i < warped[k].size(); ++i) {
            const double d = mean_ink_distance({&warped[k][i]}, other) / scale;
            consensus_weight_[k][i] = std::max(floor, 1 / (1 + d * d));
        }
    }
}

double IntervalSynthesis::fade(int side, double t) const {
    if (!(params_.key_fade > 0)) return 1.0;
    const double d = side == 0 ? t : 1 - t;
    return std::min(1.0, d / params_.key_fade);
}

// Stage 3: key strokes and candidates warped to t (S_k(t), Sec. 3.2); near a
// key, its candidates approach their key stroke (SynthesisParams::key_fade).
void IntervalSynthesis::prepare(double t, PreparedFrame& pf, CpuDensityEngine* stamper) const {
    PhaseTimer timer(profile_);
    pf.t = t;
    pf.warp = warp_.at(t);
    const FrameWarp* frame_warp = pf.warp.get();
    for (int k = 0; k < 2; ++k) {
        warp_embedded(*frame_warp, sides_[k].stroke_embeddings, pf.warped_keys[k]);
        pf.warped_key_length[k].resize(pf.warped_keys[k].size());
        for (size_t i = 0; i < pf.warped_keys[k].size(); ++i)
            pf.warped_key_length[k][i] = arc_length(pf.warped_keys[k][i]);
    }
    const size_t n = history_.size();
    pf.cands.resize(n);
    for (size_t g = 0; g < n; ++g) {
        const int side = side_of(g);
        FrameCandidate& fc = pf.cands[g];
        fc.side = KeySide(side);
        fc.key_stroke = candidate_of(g).key_stroke_index;
        frame_warp->apply(sides_[side].candidate_embeddings[side == 0 ? g : g - n0_], fc.points);
        const double a = fade(side, t);
        if (a < 1) {
            const std::vector<Vec2>& key = pf.warped_keys[side][size_t(fc.key_stroke)];
            for (size_t i = 0; i < fc.points.size() && i < key.size(); ++i)
                fc.points[i] = key[i] + a * (fc.points[i] - key[i]);
        }
        fc.length = arc_length(fc.points);
        fc.weight = consensus_weight_[side][size_t(fc.key_stroke)];
    }
    timer.charge(&SynthesisProfile::warping);
    if (ink_budget_) measure_key_ink(pf);
    timer.charge(&SynthesisProfile::key_ink);
    pf.parts.clear();
    if (!stamper) return;
    pf.parts.resize(parts_.size());
    for (size_t p = 0; p < parts_.size(); ++p) {
        stamp_part(parts_[p], pf, *stamper, pf.parts[p].targets);
        stamper->read(pf.parts[p].target, pf.parts[p].attribute);
    }
}

// Stage 2 for the ink budget (once per interval): the pixel size each part
// is rendered at, 2 px (kInkBudgetScale) unless hostile widths need larger.
void IntervalSynthesis::choose_ink_scales() {
    ink_budget_ = true;
    for (Part& part : parts_) {
        std::vector<const Stroke*> strokes;
        for (int k = 0; k < 2; ++k)
            for (size_t i : part.strokes[k]) strokes.push_back(&(*sides_[k].key->strokes)[i]);
        part.ink_scale = kInkBudgetScale * ink_scale_for(strokes, 2e7);
    }
}

// Stage 3 for the ink budget: each part's I* = (1 - t) I1(t) + t I2(t), the
// rendered ink of its key strokes warped to t. Measured at every frame: a
// key warped far from its own pose can overlap itself more or less than
// either end of the interval suggests (the flour sack's key 15 warped to
// t = 0 renders 41% more ink than at t = 1/4). History-free, so prepared
// ahead on the helper thread.
void IntervalSynthesis::measure_key_ink(PreparedFrame& pf) const {
    pf.key_ink.assign(parts_.size(), 0.0);
    for (size_t p = 0; p < parts_.size(); ++p)
        for (int k = 0; k < 2; ++k) {
            const double weight = k == 0 ? 1 - pf.t : pf.t;
            if (!(weight > 0)) continue;
            InkCanvas canvas(parts_[p].ink_scale, kInkTolerance);
            for (size_t i : parts_[p].strokes[k]) canvas.add((*sides_[k].key->strokes)[i], pf.warped_keys[k][i]);
            pf.key_ink[p] += weight * canvas.ink();
        }
}

// Stage 4: a part's D* = (1 - t) D1(t) + t D2(t) from its warped key strokes
// (Sec. 3.2), stamped directly with weights 1 - t and t (the maps are linear
// in the stamps); the thickness attribute map likewise, normalized by D*
// when read. L(S1), L(S2) of the part give L* and L*_{1/2}.
void IntervalSynthesis::stamp_part(const Part& part, const PreparedFrame& pf, DensityEngine& engine,
                                   SelectionTargets& targets) const {
    engine.clear();
    targets.t = pf.t;
    for (int k = 0; k < 2; ++k) {
        const double weight = k == 0 ? 1 - pf.t : pf.t;
        for (size_t i : part.strokes[k]) {
            targets.key_length[k] += pf.warped_key_length[k][i];
            if (weight > 0) engine.stamp(pf.warped_keys[k][i], weight, (*sides_[k].key->strokes)[i].thickness);
        }
    }
}

// Stage 4 on the frame's engine: the part's D* stamped there, or the
// prepared one loaded; the frame's totals.
void IntervalSynthesis::stamp_target(size_t p, FrameSynthesis& out, SelectionTargets& targets) {
    if (now_->parts.empty()) {
        stamp_part(parts_[p], *now_, engine_, targets);
        engine_.read(own_target_, own_attribute_);
        initial_target_ = &own_target_;
        attribute_ = &own_attribute_;
    } else {
        const PreparedFrame::PartTarget& prepared = now_->parts[p];
        // Frames are prepared ahead only on the interval's own CPU engine.
        static_cast<CpuDensityEngine&>(engine_).load(prepared.target, prepared.attribute);
        targets = prepared.targets;
        initial_target_ = &prepared.target;
        attribute_ = &prepared.attribute;
    }
    out.key_length[0] += targets.key_length[0];
    out.key_length[1] += targets.key_length[1];
    out.target_integral += initial_target_->integral();
    out.L_star += targets.L_star();
}

// Stage 5: the temporal strategy (Sec. 3.4). Kept strokes (Δa) enter Ŝ
// first, perturbed by β, and are subtracted from D*; strokes that
// disappeared less than Δd frames ago are excluded. Under the share
// criterion a kept stroke also takes its key stroke's other candidates out;
// under the balanced budget a kept stroke is let go when its side already
// holds its share of L* (so frames near a key are not held by the other key).
void IntervalSynthesis::keep_strokes(const Part& part, int fi, const SelectionTargets& targets,
                                     std::vector<char>& eligible, double selected[2]) {
    const Strategy& strategy = params_.strategy;
    kept_points_.clear();
    kept_ids_.clear();
    for (size_t g : part.candidates) {
        const History& h = history_[g];
        if (h.present && h.forced_until >= fi) {
            std::vector<Vec2> pts = now_->cands[g].points;
            if (strategy.beta > 0) {
                Rng rng(hash_key({seed_, 0x6265u /* "be" */, uint64_t(fi), g}));
                const double b = strategy.beta;
                double L[4] = {rng.uniform(-b, b), rng.uniform(-b, b), rng.uniform(-b, b), rng.uniform(-b, b)};
                bound_perturbation(pts, ink_offset_for(params_), L);
                pts = linear_perturbation(pts, L);
            }
            const int side = side_of(g);
            const double length = arc_length(pts);
            if (balanced(params_.rule.budget) &&
                selected[side] + length > targets.side_target(side) + kKeptSlack * targets.L_star())
                continue;
            engine_.stamp(pts, -1.0, 0.0);
            selected[side] += length;
            kept_points_.push_back(std::move(pts));
            kept_ids_.push_back(g);
        } else if (!h.present && fi - 1 - h.last_present < strategy.delta_d) {
            eligible[g] = 0;  // gap so far shorter than Δd
        } else if (params_.rule.criterion == CoverageCriterion::Share) {
            const History& kh = key_history_[side_of(g)][size_t(now_->cands[g].key_stroke)];
            if (!kh.present && fi - 1 - kh.last_present < strategy.delta_d) eligible[g] = 0;
        }
    }
    for (size_t g : kept_ids_) exclude_with_siblings(g, eligible);
}

// A shown candidate leaves the frame's selection, and under the share
// criterion so do the other candidates of its key stroke.
void IntervalSynthesis::exclude_with_siblings(size_t g, std::vector<char>& eligible) const {
    eligible[g] = 0;
    if (params_.rule.criterion != CoverageCriterion::Share) return;
    for (size_t o : candidates_of_key_stroke_[side_of(g)][size_t(candidate_of(g).key_stroke_index)]) eligible[o] = 0;
}

// Stage 6: Algorithm 1 (or its batched / naive variants) on the part's candidates.
std::vector<int> IntervalSynthesis::select(const Part& part, const std::vector<char>& eligible,
                                           const SelectionTargets& targets, double selected[2]) {
    const DensityParams& dp = params_.density;
    if (params_.selection == Selection::Batched)
        return select_strokes_batched(now_->cands, eligible, targets, dp, params_.batch, engine_, selected, profile_);
    if (params_.selection == Selection::Exact)
        return select_strokes(now_->cands, eligible, targets, engine_, selected, profile_, params_.rule);
    DensityMap target, attribute;
    engine_.read(target, attribute);
    const double t = targets.t;
    return select_strokes_naive(now_->cands, eligible, targets, dp, target, selected, profile_, [&](DensityMap& d) {
        // D* from scratch: the part's key strokes, then its kept strokes.
        std::fill(d.value.begin(), d.value.end(), 0.0);
        for (int k = 0; k < 2; ++k)
            for (size_t i : part.strokes[k]) stamp_polyline_direct(now_->warped_keys[k][i], dp, k == 0 ? 1 - t : t, d);
        for (const auto& kp : kept_points_) stamp_polyline_direct(kp, dp, -1.0, d);
    });
}

// Stage 7b, the ink budget (LengthBudget::Ink): strokes that add up to L*
// may still render more or less ink than the keys, because they overlap each
// other less or more than each key's own strokes do, or their thickness
// (read from A*) is not what the keys' pressure gave them. The part's
// strokes get one width factor that brings their rendered ink to I*, within
// kInkSlack (at most kInkRounds corrections, the factor within
// [1 / kInkGrowth, kInkGrowth]). Geometry, and so every density measure, is
// left as Algorithm 1 picked it (docs/method.md, "The ink budget").
void IntervalSynthesis::match_ink(size_t p, size_t first, FrameSynthesis& out) const {
    const Part& part = parts_[p];
    const double target = now_->key_ink[p];
    if (!(target > 0) || first == out.strokes.size()) return;
    PhaseTimer timer(profile_);
    auto ink_at = [&](double factor) {
        InkCanvas canvas(part.ink_scale, kInkTolerance);
        for (size_t i = first; i < out.strokes.size(); ++i) canvas.add(out.strokes[i], factor);
        return canvas.ink();
    };
    double factor = 1, ink = ink_at(1);
    for (int round = 1; ink > 0 && std::fabs(ink / target - 1) > kInkSlack; ++round) {
        factor = std::clamp(factor * target / ink, 1 / kInkGrowth, kInkGrowth);
        if (round == kInkRounds) break;  // the last correction is not measured
        ink = ink_at(factor);
    }
    if (factor != 1)
        for (size_t i = first; i < out.strokes.size(); ++i) out.strokes[i].thickness *= factor;
    timer.charge(&SynthesisProfile::ink_budget);
}

// Stage 7: an output stroke, its thickness per point read from the part's
// interpolated thickness map, and its reference flow (Sec. 4.2): the warp's
// motion of its candidate since the previous frame (the key fade is the
// stroke's own motion, not the contour's).
void IntervalSynthesis::emit(size_t g, const std::vector<Vec2>& pts, bool kept, FrameSynthesis& out) const {
    const Stroke& key = key_stroke_of(g);
    const Candidate& cand = candidate_of(g);
    Stroke s;
    s.id = int(out.strokes.size());
    s.points = pts;
    s.color = key.color;
    s.from = {sides_[side_of(g)].key->key_index, cand.key_stroke_id, cand.index};
    std::vector<double> width(pts.size());
    double max_width = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
        const double d = initial_target_->at(pts[i]);
        const double thickness = d > 1e-12 ? attribute_->at(pts[i]) / d : key.thickness;
        width[i] = thickness * key.pressure[i];
        max_width = std::max(max_width, width[i]);
    }
    s.thickness = max_width > 0 ? max_width : key.thickness;
    s.pressure.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) s.pressure[i] = max_width > 0 ? width[i] / max_width : key.pressure[i];
    const Embedding& embedding = sides_[side_of(g)].candidate_embeddings[g < n0_ ? g : g - n0_];
    std::vector<Vec2> v, before;
    now_->warp->apply(embedding, v);
    previous_warp_->apply(embedding, before);
    for (size_t i = 0; i < v.size(); ++i) v[i] -= before[i];
    out.flow.push_back(std::move(v));
    out.strokes.push_back(std::move(s));
    out.refs.push_back(g < n0_ ? CandidateRef{KeySide::First, int(g), cand.key_stroke_index}
                               : CandidateRef{KeySide::Second, int(g - n0_), cand.key_stroke_index});
    out.kept.push_back(kept ? 1 : 0);
}

// Stage 8: histories; appearing strokes get their lifetime (Δa).
void IntervalSynthesis::update_histories(int fi, const std::vector<char>& now) {
    const Strategy& strategy = params_.strategy;
    for (size_t g = 0; g < history_.size(); ++g) {
        History& h = history_[g];
        if (now[g]) {
            if (!h.present) {
                int lifetime = strategy.delta_a - 1;  // further frames it must stay
                if (fi == 0 && !strategy.sync && strategy.delta_a > 0) {
                    // Desynchronized start: initial lifetimes in [0, Δa).
                    Rng rng(hash_key({seed_, 0x6c69u /* "li" */, g}));
                    lifetime = int(rng.below(uint64_t(strategy.delta_a)));
                }
                h.forced_until = fi + lifetime;
            }
            h.last_present = fi;
        }
        h.present = now[g] != 0;
    }
    for (int k = 0; k < 2; ++k)
        for (History& kh : key_history_[k]) kh.present = false;
    for (size_t g = 0; g < history_.size(); ++g) {
        if (!now[g]) continue;
        History& kh = key_history_[side_of(g)][size_t(now_->cands[g].key_stroke)];
        kh.present = true;
        kh.last_present = fi;
    }
    previous_warp_ = now_->warp;
}

// Stage 9: the diagnostics asked for (only the metrics report reads them).
void IntervalSynthesis::measure_diagnostics(const PreparedFrame& pf, FrameSynthesis& out) const {
    if (params_.diagnostics) measure_coverage(pf, out);
    if (params_.ink_diagnostics) measure_ink(pf, out);
}

// Stage 9's coverage diagnostics (SynthesisParams::diagnostics): key
// coverage (weighted by 1 - t and t) overall and per part, and the frame's
// median stroke length against the keys'.
void IntervalSynthesis::measure_coverage(const PreparedFrame& pf, FrameSynthesis& out) const {
    const double t = pf.t;
    std::vector<const std::vector<Vec2>*> lines;
    std::vector<double> lengths;
    for (const Stroke& s : out.strokes) {
        lines.push_back(&s.points);
        lengths.push_back(arc_length(s));
    }
    const SegmentIndex index(lines, kCoverageRadius);
    double all_near = 0, all_total = 0;
    for (const Part& part : parts_) {
        double near = 0, total = 0;
        for (int k = 0; k < 2; ++k) {
            const double w = k == 0 ? 1 - t : t;
            for (size_t i : part.strokes[k])
                for (const Vec2& p : pf.warped_keys[k][i]) {
                    total += w;
                    if (index.near(p)) near += w;
                }
        }
        out.part_coverage.push_back(total > 0 ? near / total : 1.0);
        all_near += near;
        all_total += total;
    }
    out.key_coverage = all_total > 0 ? all_near / all_total : 1.0;
    out.median_length = median_of(lengths);
    out.key_median_length = (1 - t) * median_of(pf.warped_key_length[0]) + t * median_of(pf.warped_key_length[1]);
}

// The frame's rendered ink against its keys' (each warped to t, interpolated
// by t), and how far its ink lies from theirs: the mean distance of its ink
// to the nearest ink of either key at t, over the keys' own mean distance
// to each other (both ways): 0 when every stroke lies on key ink, 1 when the
// frame's ink is as far from the keys' as the keys are from each other.
void IntervalSynthesis::measure_ink(const PreparedFrame& pf, FrameSynthesis& out) const {
    std::vector<Stroke> keys[2];
    std::vector<const Stroke*> drawn[3];
    std::vector<const std::vector<Vec2>*> lines[3];
    for (int k = 0; k < 2; ++k) {
        const std::vector<Stroke>& key = *sides_[k].key->strokes;
        for (size_t i = 0; i < key.size(); ++i) {
            Stroke s = key[i];
            s.points = pf.warped_keys[k][i];
            keys[k].push_back(std::move(s));
        }
        for (const Stroke& s : keys[k]) {
            drawn[k].push_back(&s);
            lines[k].push_back(&s.points);
        }
    }
    for (const Stroke& s : out.strokes) {
        drawn[2].push_back(&s);
        lines[2].push_back(&s.points);
    }
    // One scale for the three, so their ink compares (1 unless widths are hostile).
    std::vector<const Stroke*> all = drawn[0];
    all.insert(all.end(), drawn[1].begin(), drawn[1].end());
    all.insert(all.end(), drawn[2].begin(), drawn[2].end());
    const double scale = ink_scale_for(all, 2e7);
    const double t = pf.t;
    const double key_ink = (1 - t) * rendered_ink(drawn[0], scale) + t * rendered_ink(drawn[1], scale);
    out.ink_ratio = key_ink > 0 ? rendered_ink(drawn[2], scale) / key_ink : 1.0;

    std::vector<const std::vector<Vec2>*> both = lines[0];
    both.insert(both.end(), lines[1].begin(), lines[1].end());
    constexpr double kCell = 4;
    const SegmentIndex key_ink_index(both, kInkDistanceCap, kCell);
    const SegmentIndex first(lines[0], kInkDistanceCap, kCell), second(lines[1], kInkDistanceCap, kCell);
    out.ink_distance = mean_ink_distance(lines[2], key_ink_index);
    const double between = 0.5 * (mean_ink_distance(lines[0], second) + mean_ink_distance(lines[1], first));
    out.looseness = out.ink_distance / std::max(kMinKeyInkDistance, between);
}

FrameSynthesis IntervalSynthesis::frame(int fi, const PreparedFrame& pf) {
    PhaseTimer timer(profile_);
    now_ = &pf;
    const double t = pf.t;
    FrameSynthesis out;
    out.t = t;
    if (profile_) ++profile_->frames;
    out.min_candidate_length = pf.cands.empty() ? 0 : pf.cands[0].length;
    for (const FrameCandidate& c : pf.cands) {
        out.max_candidate_length = std::max(out.max_candidate_length, c.length);
        out.min_candidate_length = std::min(out.min_candidate_length, c.length);
    }
    std::vector<char> now(pf.cands.size(), 0);
    std::vector<char> eligible(pf.cands.size(), 0);
    for (size_t p = 0; p < parts_.size(); ++p) {
        const Part& part = parts_[p];
        SelectionTargets targets;
        stamp_target(p, out, targets);
        timer.charge(&SynthesisProfile::target_density);
        for (size_t g : part.candidates) eligible[g] = 1;
        double selected[2] = {0, 0};
        keep_strokes(part, fi, targets, eligible, selected);
        timer.charge(&SynthesisProfile::selection);
        const std::vector<int> picks = select(part, eligible, targets, selected);
        timer = PhaseTimer(profile_);
        const size_t first = out.strokes.size();
        for (size_t k = 0; k < kept_ids_.size(); ++k) emit(kept_ids_[k], kept_points_[k], true, out);
        for (int pick : picks) emit(size_t(pick), pf.cands[size_t(pick)].points, false, out);
        timer.charge(&SynthesisProfile::assembly);
        if (params_.rule.budget == LengthBudget::Ink) {
            match_ink(p, first, out);
            timer = PhaseTimer(profile_);
        }
        for (size_t g : kept_ids_) now[g] = 1;
        for (int pick : picks) now[size_t(pick)] = 1;
        for (size_t g : part.candidates) eligible[g] = 0;
        out.selected_length[0] += selected[0];
        out.selected_length[1] += selected[1];
    }
    timer.charge(&SynthesisProfile::other);
    update_histories(fi, now);
    timer.charge(&SynthesisProfile::assembly);
    now_ = nullptr;
    return out;
}

// The frame loop with a second thread: while frame f is synthesized, the
// helper measures frame f - 1 (stage 9) and prepares frame f + 1 (stages 3
// and 4, with its own engine for the stamps). Each stage does the same work
// on the same data as on one thread, so the frames are the same; a frame is
// handed on once measured, in order.
void synthesize_ahead(IntervalSynthesis& synthesis, const GridSpec& grid, const SynthesisParams& params,
                      const std::vector<double>& times, const FrameConsumer& consume) {
    PreparedFrame slots[2];
    CpuDensityEngine stamper(grid, params.density);
    FrameSynthesis made;  // frame f - 1, until measured
    synthesis.prepare(times[0], slots[0], &stamper);
    auto started = std::chrono::steady_clock::now();
    for (size_t f = 0; f <= times.size(); ++f) {
        std::future<void> helper = std::async(std::launch::async, [&, f] {
            if (f > 0) synthesis.measure_diagnostics(slots[(f - 1) % 2], made);
            if (f + 1 < times.size()) synthesis.prepare(times[f + 1], slots[(f + 1) % 2], &stamper);
        });
        FrameSynthesis next;
        if (f < times.size()) next = synthesis.frame(int(f), slots[f % 2]);
        helper.get();
        const auto now = std::chrono::steady_clock::now();
        if (f > 0) {
            made.seconds = std::chrono::duration<double>(now - started).count();
            consume(f - 1, std::move(made));
        }
        made = std::move(next);
        started = now;
    }
}

}  // namespace

void synthesize_interval(const KeyLayerInput& first, const KeyLayerInput& second, const IntervalWarp& registration,
                         const GridSpec& grid, const std::vector<double>& times, const SynthesisParams& params,
                         uint64_t seed, const FrameConsumer& consume, SynthesisProfile* profile,
                         DensityEngine* engine_in, int threads) {
    // The CPU reference unless the caller brings another engine (GL).
    std::unique_ptr<DensityEngine> own_engine;
    if (!engine_in) own_engine = std::make_unique<CpuDensityEngine>(grid, params.density);
    DensityEngine& engine = engine_in ? *engine_in : *own_engine;
    IntervalSynthesis synthesis(first, second, registration, params, seed, engine, profile);
    const bool ahead = threads > 1 && own_engine && !profile && times.size() > 1;
    if (ahead) {
        synthesize_ahead(synthesis, grid, params, times, consume);
        return;
    }
    PreparedFrame pf;
    for (size_t f = 0; f < times.size(); ++f) {
        const auto started = std::chrono::steady_clock::now();
        synthesis.prepare(times[f], pf, nullptr);
        FrameSynthesis frame = synthesis.frame(int(f), pf);
        PhaseTimer timer(profile);
        synthesis.measure_diagnostics(pf, frame);
        timer.charge(&SynthesisProfile::diagnostics);
        frame.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        consume(f, std::move(frame));
    }
}

std::vector<FrameSynthesis> synthesize_interval(const KeyLayerInput& first, const KeyLayerInput& second,
                                                const IntervalWarp& registration, const GridSpec& grid,
                                                const std::vector<double>& times, const SynthesisParams& params,
                                                uint64_t seed, SynthesisProfile* profile, DensityEngine* engine,
                                                int threads) {
    std::vector<FrameSynthesis> frames;
    frames.reserve(times.size());
    synthesize_interval(
        first, second, registration, grid, times, params, seed,
        [&](size_t, FrameSynthesis&& f) { frames.push_back(std::move(f)); }, profile, engine, threads);
    return frames;
}

}  // namespace ib
