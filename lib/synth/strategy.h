// Temporal strategies {Δd, Δa, β} (paper Sec. 3.4): the parameters, and the
// state they keep across the frames of one interval.
#pragma once

#include <climits>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/parsed.h"
#include "geom/stroke.h"

namespace ib {

struct Strategy {
    int delta_d = 3;     // Δd: a disappearing stroke stays away at least Δd frames
    int delta_a = 3;     // Δa: an appearing stroke is kept at least Δa frames
    double beta = 0.05;  // β: linear-perturbation amplitude of kept strokes
    bool sync = false;   // first-frame lifetimes all Δa (the paper's "sync" variant)

    bool operator==(const Strategy& o) const {
        return delta_d == o.delta_d && delta_a == o.delta_a && beta == o.beta && sync == o.sync;
    }
};

// Parses "Δd,Δa,β" or "Δd,Δa,β,sync" (e.g. "3,3,0.05").
Parsed<Strategy> parse_strategy(const std::string& text);
std::string format_strategy(const Strategy& s);

// What the strategy remembers of each candidate of an interval (ids
// 0..n-1) from frame to frame, and of each key stroke: under the share
// criterion a key stroke is the unit the strategy tracks (its candidates
// take turns), so Δd keeps a key stroke away once none of its candidates is
// shown. Frames are indexed 0, 1, ... in order.
class StrategyState {
public:
    // `key_stroke_slot[g]`: the key stroke of candidate g, in [0, key_stroke_slots).
    StrategyState(const Strategy& strategy, uint64_t seed, std::vector<size_t> key_stroke_slot,
                  size_t key_stroke_slots);

    // Δa: g was shown at the previous frame and its lifetime runs through frame fi.
    bool kept(size_t g, int fi) const {
        const History& h = history_[g];
        return h.present && h.forced_until >= fi;
    }
    // Δd: g, not shown at the previous frame, disappeared fewer than Δd frames before fi.
    bool held_back(size_t g, int fi) const { return recently_gone(history_[g], fi); }
    // Δd for g's key stroke: none of its candidates shown for fewer than Δd frames.
    bool key_stroke_held_back(size_t g, int fi) const { return recently_gone(key_history_[slot_[g]], fi); }
    // β: a kept stroke's points at frame fi, linearly perturbed (Eq. 1) by a
    // random L in [-β, β]^4 keyed by the seed, frame and candidate, scaled
    // down so that its points move `max_mean` px on average at most
    // (infinity: as drawn, the paper's).
    std::vector<Vec2> perturbed(size_t g, int fi, const std::vector<Vec2>& points, double max_mean) const;
    // After frame fi, which candidates it shows (shown[g] != 0): appearing
    // ones get their lifetime (Δa), desynchronized at frame 0 unless `sync`.
    void update(int fi, const std::vector<char>& shown);

private:
    struct History {
        bool present = false;            // shown at the previous frame
        int last_present = INT_MIN / 2;  // last frame index it was shown at
        int forced_until = -1;           // kept (Δa) through this frame index
    };
    bool recently_gone(const History& h, int fi) const {
        return !h.present && fi - 1 - h.last_present < strategy_.delta_d;
    }

    Strategy strategy_;
    uint64_t seed_;
    std::vector<size_t> slot_;
    std::vector<History> history_;
    std::vector<History> key_history_;
};

}  // namespace ib
