#include "synth/interval_layout.h"

#include <algorithm>

#include "geom/bucket_grid.h"
#include "geom/visibility.h"
#include "synth/key_embedding.h"

namespace ib {

namespace {

// Stage 1: a key's strokes and candidates embedded in the warp; candidates
// in their key stroke's unit.
EmbeddedKey embed_key(const KeyLayerInput& key, KeySide side, const IntervalWarp& registration) {
    EmbeddedKey embedded;
    embedded.key = key;
    embedded.stroke_embeddings = embed_key_strokes(registration, side, *key.strokes, key.source);
    for (const Candidate& c : *key.candidates)
        embedded.candidate_embeddings.push_back(registration.warp->embed(
            side, c.points, embedded.stroke_embeddings[size_t(c.key_stroke_index)].unit));
    return embedded;
}

// Stage 2: the parts, in increasing unit order.
std::vector<Part> make_parts(const EmbeddedKey keys[2]) {
    std::vector<Part> parts;
    auto part_of = [&](int unit) -> Part& {
        auto it = std::lower_bound(parts.begin(), parts.end(), unit, [](const Part& p, int u) { return p.unit < u; });
        if (it != parts.end() && it->unit == unit) return *it;
        Part fresh;
        fresh.unit = unit;
        return *parts.insert(it, std::move(fresh));
    };
    for (int k = 0; k < 2; ++k)
        for (size_t i = 0; i < keys[k].stroke_embeddings.size(); ++i)
            part_of(keys[k].stroke_embeddings[i].unit).strokes[k].push_back(i);
    size_t g = 0;
    for (int k = 0; k < 2; ++k)
        for (const Candidate& c : *keys[k].key.candidates)
            part_of(keys[k].stroke_embeddings[size_t(c.key_stroke_index)].unit).candidates.push_back(g++);
    return parts;
}

// The thresholds a key's strokes are read with in this interval (see
// IntervalLayout::thresholds): the first key's own; the second key's as
// shown at its frame, hidden (kHiddenThreshold) or always visible (0).
std::vector<double> interval_thresholds(const Stroke& s, KeySide side) {
    if (!has_visibility(s)) return {};
    if (side == KeySide::First) return s.visibility;
    std::vector<double> at_key(s.visibility.size());
    for (size_t i = 0; i < at_key.size(); ++i) at_key[i] = visible_at(s.visibility[i], 0.0) ? 0.0 : kHiddenThreshold;
    if (std::all_of(at_key.begin(), at_key.end(), [](double tau) { return tau == 0; })) return {};
    return at_key;
}

// Key 2's points within this distance (px) of a point of key 1 carried to
// t = 1 take its appearing threshold (transfer_appearances).
constexpr double kAppearanceReach = 4.0;

// Frite's visibility tool copies what is new in key 2 into key 1 as
// appearing strokes; key 2's own strokes there must appear with them, or
// they would fade in (at the blend's weight t) before key 1's copies grow.
// Each point of key 2 nearest (within kAppearanceReach) to a point of key 1
// that appears, with key 1 carried to t = 1, takes that point's threshold.
void transfer_appearances(const EmbeddedKey keys[2], const Warp& warp, std::vector<std::vector<double>> thresholds[2]) {
    const std::vector<Stroke>& first = *keys[0].key.strokes;
    const bool appears = std::any_of(first.begin(), first.end(), [](const Stroke& s) {
        return std::any_of(s.visibility.begin(), s.visibility.end(), [](double tau) { return tau > 0; });
    });
    if (!appears) return;
    const std::shared_ptr<const FrameWarp> at_second = warp.at(1.0);
    BucketGrid grid(kAppearanceReach);
    std::vector<std::pair<Vec2, double>> points;  // key 1 at t = 1, with each point's threshold (0: none)
    std::vector<Vec2> warped;
    for (size_t i = 0; i < first.size(); ++i) {
        at_second->apply(keys[0].stroke_embeddings[i], warped);
        for (size_t j = 0; j < warped.size(); ++j) {
            grid.insert(warped[j], uint32_t(points.size()));
            points.emplace_back(warped[j], j < first[i].visibility.size() ? first[i].visibility[j] : 0.0);
        }
    }
    const std::vector<Stroke>& second = *keys[1].key.strokes;
    for (size_t i = 0; i < second.size(); ++i) {
        std::vector<double>& tau = thresholds[1][i];
        bool any = false;
        std::vector<double> moved = tau.empty() ? std::vector<double>(second[i].size(), 0.0) : tau;
        for (size_t j = 0; j < moved.size(); ++j) {
            if (moved[j] != 0) continue;  // hidden at key 2's frame: stays hidden
            double best = kAppearanceReach * kAppearanceReach, found = 0;
            grid.for_each_within(grid.bucket_of(second[i].points[j]), 1, [&](const std::vector<uint32_t>& ids) {
                for (uint32_t id : ids) {
                    const Vec2 d = points[id].first - second[i].points[j];
                    if (glm::dot(d, d) < best) {
                        best = glm::dot(d, d);
                        found = points[id].second;
                    }
                }
                return true;
            });
            if (found > 0) {
                moved[j] = found;
                any = true;
            }
        }
        if (any) tau = std::move(moved);
    }
}

}  // namespace

IntervalLayout::IntervalLayout(const KeyLayerInput& first, const KeyLayerInput& second,
                               const IntervalWarp& registration)
    : warp_(*registration.warp), n0_(first.candidates->size()) {
    keys_[0] = embed_key(first, KeySide::First, registration);
    keys_[1] = embed_key(second, KeySide::Second, registration);
    parts_ = make_parts(keys_);
    part_of_candidate_.resize(candidate_count());
    for (size_t p = 0; p < parts_.size(); ++p)
        for (size_t g : parts_[p].candidates) part_of_candidate_[g] = p;
    size_t g = 0;
    for (int k = 0; k < 2; ++k) {
        siblings_[k].resize(key_strokes(k).size());
        for (const Candidate& c : *keys_[k].key.candidates) siblings_[k][size_t(c.key_stroke_index)].push_back(g++);
        for (const Stroke& s : key_strokes(k)) thresholds_[k].push_back(interval_thresholds(s, KeySide(k)));
    }
    transfer_appearances(keys_, warp_, thresholds_);
    for (int k = 0; k < 2; ++k)
        for (const std::vector<double>& tau : thresholds_[k]) has_visibility_ = has_visibility_ || !tau.empty();
}

CandidateRef IntervalLayout::ref(size_t g) const {
    const int key_stroke = candidate(g).key_stroke_index;
    return g < n0_ ? CandidateRef{KeySide::First, int(g), key_stroke}
                   : CandidateRef{KeySide::Second, int(g - n0_), key_stroke};
}

}  // namespace ib
