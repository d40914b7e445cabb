#include "app/review.h"

#include <algorithm>
#include <cmath>

#include "core/number_format.h"

namespace ib {

std::string ReviewReason::text() const {
    // Two significant decimals for ratios and shares, whole pixels and counts.
    const bool whole = unit == "px" || unit == "quads" || unit == "strokes";
    std::string s = name + "=" + format_fixed(value, whole ? 0 : 2);
    if (!unit.empty()) s += " " + unit;
    return s;
}

std::string Review::text() const {
    std::string s;
    for (const ReviewReason& r : reasons) s += (s.empty() ? "" : ";") + r.text();
    return s;
}

std::vector<std::string> Review::texts() const {
    std::vector<std::string> out;
    for (const ReviewReason& r : reasons) out.push_back(r.text());
    return out;
}

void Review::merge(const Review& other) {
    for (const ReviewReason& r : other.reasons) {
        auto it = std::find_if(reasons.begin(), reasons.end(), [&](const ReviewReason& o) { return o.name == r.name; });
        if (it == reasons.end()) reasons.push_back(r);
        else if (std::fabs(r.value - 1) > std::fabs(it->value - 1)) it->value = r.value;  // the worse: further from 1
    }
}

PopTracker::PopTracker(const std::vector<Stroke>& first_key) {
    drawn_[0].resize(first_key.size());
    for (size_t i = 0; i < first_key.size(); ++i) drawn_[0][i] = {1, arc_length(first_key[i])};
}

double PopTracker::step(const FrameSynthesis& frame) {
    std::vector<Drawn> now[2];
    now[0].resize(drawn_[0].size());
    now[1].resize(drawn_[1].size());
    for (size_t s = 0; s < frame.strokes.size() && s < frame.refs.size(); ++s) {
        std::vector<Drawn>& d = now[int(frame.refs[s].side)];
        const size_t k = size_t(std::max(0, frame.refs[s].key_stroke));
        if (k >= d.size()) d.resize(k + 1);
        d[k].count += 1;
        d[k].length += arc_length(frame.strokes[s]);
    }
    double changed = 0, total = 0;
    for (int side = 0; side < 2; ++side) {
        std::vector<Drawn>& before = drawn_[side];
        if (before.size() < now[side].size()) before.resize(now[side].size());
        if (now[side].size() < before.size()) now[side].resize(before.size());
        for (size_t k = 0; k < before.size(); ++k) {
            const Drawn& a = before[k];
            const Drawn& b = now[side][k];
            total += a.length + b.length;
            // The unmatched strokes of the side that drew more, at its mean length.
            if (b.count > a.count) changed += b.length * double(b.count - a.count) / double(b.count);
            if (a.count > b.count) changed += a.length * double(a.count - b.count) / double(a.count);
        }
    }
    drawn_[0] = std::move(now[0]);
    drawn_[1] = std::move(now[1]);
    const double share = total > 0 ? changed / total : 0.0;
    previous_step_ = share;
    return share;
}

Review review_frame(const ReviewSignals& s, const std::optional<IntervalRegistration>& registration, double popping,
                    double popping_before, const ReviewThresholds& th) {
    Review r;
    auto add = [&](const char* name, double value, const char* unit) { r.reasons.push_back({name, value, unit}); };
    if (!s.measured) return r;
    // What one key shows and the other does not, by the strokes' visibility,
    // is the author's: such intervals are not judged on how far apart the
    // keys lie, nor on strokes appearing.
    if (registration && !s.visibility) {
        const double residual = registration->used ? registration->fit.mean : registration->in_place.mean;
        if (residual > th.registration_px) add("registration", residual, "px");
    }
    if (s.ghosting > th.ghosting_px && !s.visibility) add("ghosting", s.ghosting, "px");
    if (s.off_canvas > th.off_canvas) add("off_canvas", s.off_canvas, "");
    if (s.keys_length < th.speck_length) return r;
    if (s.folded_quads >= th.folded_quads) add("lattice_fold", s.folded_quads, "quads");
    if (s.stretch > th.stretch) add("lattice_stretch", s.stretch, "");
    if (s.coverage < th.coverage) add("coverage", s.coverage, "");
    const double ink = s.ink_ratio();
    if (ink < th.ink_low || ink > th.ink_high) add("ink_ratio", ink, "");
    if (s.density_error > th.density_error) add("density_error", s.density_error, "");
    if (popping > th.popping && popping > th.popping_jump * popping_before && !s.visibility)
        add("popping", popping, "");
    if (s.tangles >= th.tangles) add("tangle", s.tangles, "strokes");
    return r;
}

namespace {

std::string reason_names(const Review& r) {
    std::string s;
    for (const ReviewReason& x : r.reasons) s += (s.empty() ? "" : ", ") + x.name;
    return s;
}

}  // namespace

std::string review_summary(const std::vector<long>& frames, const std::vector<Review>& reviews) {
    // Runs of flagged frames with the same reasons; three or more
    // consecutive frames read as a range (1-24).
    struct Run {
        std::vector<long> frames;
        std::string names;
    };
    std::vector<Run> runs;
    size_t flagged = 0;
    for (size_t i = 0; i < frames.size() && i < reviews.size(); ++i) {
        if (!reviews[i].flagged()) continue;
        ++flagged;
        const std::string names = reason_names(reviews[i]);
        if (runs.empty() || runs.back().names != names) runs.push_back({{}, names});
        runs.back().frames.push_back(frames[i]);
    }
    const std::string count = std::to_string(flagged) + " of " + std::to_string(frames.size()) + " frames";
    if (flagged == 0) return count + " need review";
    constexpr size_t kMostRuns = 12;  // the rest are counted (the report lists every frame)
    std::string list;
    size_t listed = 0;
    for (size_t r = 0; r < runs.size() && r < kMostRuns; ++r) {
        const std::vector<long>& f = runs[r].frames;
        std::string part;
        for (size_t i = 0; i < f.size();) {
            size_t j = i;
            while (j + 1 < f.size() && f[j + 1] == f[j] + 1) ++j;
            if (j - i >= 2) part += (part.empty() ? "" : ", ") + std::to_string(f[i]) + "-" + std::to_string(f[j]);
            else
                for (size_t k = i; k <= j; ++k) part += (part.empty() ? "" : ", ") + std::to_string(f[k]);
            i = j + 1;
        }
        list += (list.empty() ? "" : ", ") + part + " (" + runs[r].names + ")";
        listed += f.size();
    }
    if (listed < flagged) list += ", and " + std::to_string(flagged - listed) + " more";
    return count + (flagged == 1 ? " needs" : " need") + " review: " + list;
}

}  // namespace ib
