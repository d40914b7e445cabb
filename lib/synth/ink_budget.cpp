#include "synth/ink_budget.h"

#include <algorithm>
#include <cmath>

#include "synth/key_embedding.h"

namespace ib {

namespace {

// A part's rendered ink may differ from I* by this share before its widths
// are scaled; at most kInkRounds corrections, the factor within
// [1 / kInkGrowth, kInkGrowth].
constexpr double kInkSlack = 0.03;
constexpr int kInkRounds = 2;
constexpr double kInkGrowth = 1.1;
// Ink is rendered on pixels of 2 px: a quarter of the work, and the keys'
// ink and the frame's are measured alike ...
constexpr double kInkBudgetScale = 0.5;
// ... on strokes whose points within 0.1 of those pixels of the line through
// their neighbours are dropped (fewer segments to rasterize).
constexpr double kInkTolerance = 0.1;
// A long interval's sampled key ink is interpolated between samples where
// its second difference is within this share of its value.
constexpr double kInkBend = 0.01;

}  // namespace

InkBudget::InkBudget(const IntervalLayout& layout, size_t frames) : layout_(layout) {
    for (const Part& part : layout.parts()) {
        std::vector<const Stroke*> strokes;
        for (int k = 0; k < 2; ++k)
            for (size_t i : part.strokes[k]) strokes.push_back(&layout.key_strokes(k)[i]);
        scale_.push_back(kInkBudgetScale * ink_scale_for(strokes, 2e7));
    }
    // Keys whose strokes stay put: their points at t are their embedded ones.
    static_ink_.resize(layout.parts().size());
    if (layout.has_visibility()) return;  // what is visible, so its ink, changes with t: rendered per frame
    std::vector<std::vector<Vec2>> rest;
    InkCanvas canvas;
    for (int k = 0; k < 2; ++k) {
        const std::vector<Embedding>& embeddings = layout.key(k).stroke_embeddings;
        rest.clear();
        for (const Embedding& e : embeddings) rest.push_back(e.coords);
        for (size_t p = 0; p < layout.parts().size(); ++p) {
            const std::vector<size_t>& strokes = layout.parts()[p].strokes[k];
            if (std::all_of(strokes.begin(), strokes.end(), [&](size_t i) { return embeddings[i].unit < 0; }))
                static_ink_[p][size_t(k)] = render_key(p, k, rest, canvas);
        }
    }
    if (frames > size_t(kInkSamples)) sample_key_ink(canvas);
}

void InkBudget::sample_key_ink(InkCanvas& canvas) {
    sampled_ink_.resize(layout_.parts().size());
    std::vector<std::vector<Vec2>> warped;
    for (int j = 0; j <= kInkSamples; ++j) {
        const double t = double(j) / kInkSamples;
        const std::shared_ptr<const FrameWarp> warp = layout_.warp().at(t);
        for (int k = 0; k < 2; ++k) {
            warp_embedded(*warp, layout_.key(k).stroke_embeddings, warped);
            for (size_t p = 0; p < sampled_ink_.size(); ++p)
                if (!static_ink_[p][size_t(k)]) sampled_ink_[p][size_t(k)].at.push_back(render_key(p, k, warped, canvas));
        }
    }
    // A span is interpolated where the ink bends little at both its ends:
    // the second difference at a sample within kInkBend of its value (an
    // error of about an eighth of that: 0.1%). Where a warp folds a key over
    // itself the ink bends sharply and those spans are rendered at each frame.
    for (auto& sides : sampled_ink_)
        for (SampledInk& s : sides) {
            if (s.at.empty()) continue;
            auto bends = [&](int j) {
                if (j <= 0 || j >= kInkSamples) return false;
                const double second = s.at[size_t(j - 1)] - 2 * s.at[size_t(j)] + s.at[size_t(j + 1)];
                return !(std::fabs(second) <= kInkBend * s.at[size_t(j)]);
            };
            for (int j = 0; j < kInkSamples; ++j) s.linear.push_back(!bends(j) && !bends(j + 1));
        }
}

double InkBudget::render_key(size_t part, int side, const std::vector<std::vector<Vec2>>& points,
                             InkCanvas& canvas, const std::vector<VisibleRun>* runs) const {
    canvas.reset(scale_[part], kInkTolerance);
    for (size_t i : layout_.parts()[part].strokes[side]) {
        const Stroke& key = layout_.key_strokes(side)[i];
        if (!runs || runs[side].empty() || runs[side][i].whole) {
            canvas.add(key, points[i]);
        } else if (points[i].size() >= 2) {
            canvas.add(shown_stroke(key, points[i], runs[side][i]));  // its pressure cut as its points were
        }
    }
    return canvas.ink();
}

std::vector<double> InkBudget::key_ink(double t, const std::vector<std::vector<Vec2>> warped_keys[2],
                                       InkCanvas& scratch, const std::vector<VisibleRun>* runs) const {
    const std::vector<Part>& parts = layout_.parts();
    std::vector<double> ink(parts.size(), 0.0);
    const SampledInk none;
    for (size_t p = 0; p < parts.size(); ++p)
        for (int k = 0; k < 2; ++k) {
            const double tp = layout_.part_time(p, t);  // the part's blend (its own time)
            const double weight = k == 0 ? 1 - tp : tp;
            if (!(weight > 0)) continue;
            const std::optional<double>& fixed = static_ink_[p][size_t(k)];
            const SampledInk& sampled = sampled_ink_.empty() ? none : sampled_ink_[p][size_t(k)];
            const double x = std::clamp(t, 0.0, 1.0) * kInkSamples;
            const int j = std::min(int(x), kInkSamples - 1);
            double key;
            if (fixed) {
                key = *fixed;
            } else if (!sampled.at.empty() && sampled.linear[size_t(j)]) {
                const double u = x - j;
                key = (1 - u) * sampled.at[size_t(j)] + u * sampled.at[size_t(j) + 1];
            } else {
                key = render_key(p, k, warped_keys[k], scratch, runs);
            }
            ink[p] += weight * key;
        }
    return ink;
}

double InkBudget::match(size_t part, double target, std::vector<Stroke>& strokes, size_t first,
                        InkCanvas& scratch) const {
    if (!(target > 0) || first == strokes.size()) return 0;
    auto ink_at = [&](double factor) {
        scratch.reset(scale_[part], kInkTolerance);
        for (size_t i = first; i < strokes.size(); ++i) scratch.add(strokes[i], factor);
        return scratch.ink();
    };
    double factor = 1, measured_factor = 1, ink = ink_at(1);
    for (int round = 1; ink > 0 && std::fabs(ink / target - 1) > kInkSlack; ++round) {
        factor = std::clamp(factor * target / ink, 1 / kInkGrowth, kInkGrowth);
        if (round == kInkRounds) break;  // the last correction is not measured
        ink = ink_at(factor);
        measured_factor = factor;
    }
    if (factor != 1)
        for (size_t i = first; i < strokes.size(); ++i) strokes[i].thickness *= factor;
    return ink * factor / measured_factor;  // ink grows about as the widths do
}

}  // namespace ib
