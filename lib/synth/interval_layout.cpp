#include "synth/interval_layout.h"

#include <algorithm>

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

}  // namespace

IntervalLayout::IntervalLayout(const KeyLayerInput& first, const KeyLayerInput& second,
                               const IntervalWarp& registration)
    : warp_(*registration.warp), n0_(first.candidates->size()) {
    keys_[0] = embed_key(first, KeySide::First, registration);
    keys_[1] = embed_key(second, KeySide::Second, registration);
    parts_ = make_parts(keys_);
    size_t g = 0;
    for (int k = 0; k < 2; ++k) {
        siblings_[k].resize(key_strokes(k).size());
        for (const Candidate& c : *keys_[k].key.candidates) siblings_[k][size_t(c.key_stroke_index)].push_back(g++);
        for (const Stroke& s : key_strokes(k)) {
            thresholds_[k].push_back(interval_thresholds(s, KeySide(k)));
            has_visibility_ = has_visibility_ || !thresholds_[k].back().empty();
        }
    }
}

CandidateRef IntervalLayout::ref(size_t g) const {
    const int key_stroke = candidate(g).key_stroke_index;
    return g < n0_ ? CandidateRef{KeySide::First, int(g), key_stroke}
                   : CandidateRef{KeySide::Second, int(g - n0_), key_stroke};
}

}  // namespace ib
