// An interval's candidates as synthesis indexes them (stages 1 and 2, once
// per interval): both keys' strokes and candidates embedded in the warp, one
// global id per candidate (key 1's first, then key 2's), and the parts: the
// key strokes that follow one warp unit, synthesized each on its own with
// its own D*, L* and L*_{1/2}, as the paper's layers are (Sec. 5, Fig. 13).
#pragma once

#include <string>
#include <vector>

#include "synth/candidates.h"
#include "synth/frame_synthesis.h"
#include "warp/stroke_binding.h"
#include "warp/warp.h"

namespace ib {

// One key's layer as synthesis sees it: its (prepared) strokes and their
// candidates, both in that key's configuration.
struct KeyLayerInput {
    int key_index = 0;
    std::string source;  // where the key came from, for error messages
    const std::vector<Stroke>* strokes = nullptr;
    const std::vector<Candidate>* candidates = nullptr;
};

// One key of the interval, embedded in the warp once.
struct EmbeddedKey {
    KeyLayerInput key;
    std::vector<Embedding> stroke_embeddings;
    std::vector<Embedding> candidate_embeddings;
};

// Key strokes that follow one warp unit (indices per side), and their
// candidates (global ids).
struct Part {
    int unit = -1;
    std::vector<size_t> strokes[2];
    std::vector<size_t> candidates;
};

class IntervalLayout {
public:
    // Embeds both keys (an Input error when a stroke lies outside the
    // lattice the binding requires) and groups their strokes into parts, in
    // increasing unit order. Key strokes in no unit follow the nearest one.
    // The keys' strokes and candidates must outlive the layout.
    IntervalLayout(const KeyLayerInput& first, const KeyLayerInput& second, const IntervalWarp& registration);

    const Warp& warp() const { return warp_; }
    const EmbeddedKey& key(int side) const { return keys_[side]; }
    const std::vector<Stroke>& key_strokes(int side) const { return *keys_[side].key.strokes; }
    const std::vector<Part>& parts() const { return parts_; }
    // Part p's own time at the interval's t (its unit's timing): what its
    // blend of the two keys reads, as its warp does (docs/method.md, "Each
    // part's own time").
    double part_time(size_t p, double t) const { return warp_.unit_time(parts_[p].unit, t); }
    // The part candidate g belongs to (index into parts()).
    size_t part_of(size_t g) const { return part_of_candidate_[g]; }

    size_t candidate_count() const { return n0_ + keys_[1].key.candidates->size(); }
    int side_of(size_t g) const { return g < n0_ ? 0 : 1; }
    const Candidate& candidate(size_t g) const {
        return g < n0_ ? (*keys_[0].key.candidates)[g] : (*keys_[1].key.candidates)[g - n0_];
    }
    const Stroke& key_stroke_of(size_t g) const {
        return key_strokes(side_of(g))[size_t(candidate(g).key_stroke_index)];
    }
    const Embedding& embedding_of(size_t g) const {
        return keys_[side_of(g)].candidate_embeddings[g < n0_ ? g : g - n0_];
    }
    CandidateRef ref(size_t g) const;
    // Stroke visibility (geom/visibility.h): the thresholds key stroke `i`
    // of `side` is read with at the interval's t; empty: always visible.
    // Key 1's strokes use their own; key 2's are shown as at key 2's frame
    // (t = 0 of its own interval): what is hidden there stays hidden; and
    // where key 1 grows into key 2 (its appearing points carried to t = 1
    // land on key 2's), key 2's points appear with key 1's.
    const std::vector<double>& thresholds(int side, size_t i) const { return thresholds_[side][i]; }
    bool has_visibility() const { return has_visibility_; }
    // The candidates of g's key stroke, g among them (global ids).
    const std::vector<size_t>& siblings(size_t g) const {
        return siblings_[side_of(g)][size_t(candidate(g).key_stroke_index)];
    }
    // One index over both keys' strokes (key 1's first), for state kept per key stroke.
    size_t key_stroke_slot(size_t g) const {
        return (g < n0_ ? 0 : key_strokes(0).size()) + size_t(candidate(g).key_stroke_index);
    }
    size_t key_stroke_slots() const { return key_strokes(0).size() + key_strokes(1).size(); }
    // key_stroke_slot of every candidate, by global id (what StrategyState tracks per key stroke).
    std::vector<size_t> key_stroke_slot_of_candidates() const {
        std::vector<size_t> slot(candidate_count());
        for (size_t g = 0; g < slot.size(); ++g) slot[g] = key_stroke_slot(g);
        return slot;
    }

private:
    const Warp& warp_;
    EmbeddedKey keys_[2];
    std::vector<Part> parts_;
    size_t n0_ = 0;
    std::vector<std::vector<size_t>> siblings_[2];  // per side and key stroke
    std::vector<size_t> part_of_candidate_;             // by global id
    std::vector<std::vector<double>> thresholds_[2];  // per side and key stroke
    bool has_visibility_ = false;
};

}  // namespace ib
