// What one synthesized frame holds (Ŝ with each stroke's candidate, the
// strategy's kept strokes, the reference motion flow) and the figures tests
// and the metrics report read from it.
#pragma once

#include <vector>

#include "geom/stroke.h"
#include "warp/warp.h"

namespace ib {

// Identifies a candidate of an interval: its side and index in that side's list.
struct CandidateRef {
    KeySide side = KeySide::First;
    int index = 0;
    int key_stroke = 0;  // index of its key stroke among that key's prepared strokes
    bool operator==(const CandidateRef& o) const { return side == o.side && index == o.index; }
};

// What the review (app/review.h; docs/metrics.md, "Review") reads of a
// frame, measured in every run (SynthesisParams::review) at little cost.
struct ReviewSignals {
    bool measured = false;
    // Ghosting: the 75th percentile of the distance from each key's ink at
    // t to the other key's (both ways, every 8th point, capped at
    // kInkDistanceCap), px: a quarter of the keys' ink may be drawn in one
    // key only (detail added or left out) without counting.
    double ghosting = 0;
    // The least share of a part's key points at t (every 8th, weighted by
    // 1 - t and t) within kCoverageRadius of the frame's strokes.
    double coverage = 1;
    // The lattice at t: inked quads (holding a key point) turned over, at t
    // or in key 2, where key 1's is not, and the largest area ratio of an inked quad to its
    // keys' interpolated area (>= 1, either way).
    int folded_quads = 0;
    double stretch = 1;
    // Strokes with a point turning back (> 150 degrees) where their key
    // stroke turns less than 60 degrees.
    int tangles = 0;
    // Share of the frame's points off the canvas, less the keys' share at t.
    double off_canvas = 0;
    // Rendered ink over I* summed over parts (the ink budget), else L(Ŝ) over
    // the keys' interpolated length; the sums behind it.
    double ink_drawn = 0, ink_target = 0;
    double ink_ratio() const { return ink_target > 0 ? ink_drawn / ink_target : 1.0; }
    double density_error = 0;  // E_d (Sec. 4.3, Eq. 12)
    double keys_length = 0;    // the parts' key strokes at t, blended at their times, px
    bool visibility = false;   // the interval's strokes appear or vanish by their visibility
};

// What one synthesized frame holds, with the figures tests and reports need.
struct FrameSynthesis {
    double t = 0;
    std::vector<Stroke> strokes;         // Ŝ, output order: kept strokes first, then picks
    std::vector<CandidateRef> refs;      // candidate of each stroke
    std::vector<char> kept;              // 1 when carried by the strategy (Δa), 0 when picked
    // Reference motion flow v(x_i) at each point of each stroke: the warp's
    // motion of that point from the previous frame (the first key for the
    // first inbetween) to this one (paper Sec. 4.2, Eq. 10).
    std::vector<std::vector<Vec2>> flow;
    double key_length[2] = {0, 0};       // L(S1), L(S2) at t
    double L_star = 0;                   // L*
    double selected_length[2] = {0, 0};  // L(Ŝ1), L(Ŝ2)
    double target_integral = 0;          // I[D*] before synthesis (all parts)
    // Longest and shortest candidate the frame could keep or pick (0: none).
    double max_candidate_length = 0, min_candidate_length = 0;
    // Diagnostics (docs/metrics.md): key coverage is the share of both keys'
    // points, warped to t and weighted by 1 - t and t, within
    // kCoverageRadius of a synthesized stroke; per part likewise.
    double key_coverage = 1;
    std::vector<double> part_coverage;
    double median_length = 0;            // median L of the frame's strokes
    double key_median_length = 0;        // (1-t) median L(S1) + t median L(S2), at t
    // Ink diagnostics (SynthesisParams::ink_diagnostics; docs/metrics.md):
    // the frame's rendered ink over (1-t) ink(S1(t)) + t ink(S2(t)), and the
    // mean distance of its ink to the keys' ink at t (px), alone and over the
    // mean distance between the two keys' ink (looseness).
    double ink_ratio = 1;
    double ink_distance = 0;
    double looseness = 0;
    ReviewSignals review;
    double seconds = 0;                  // wall time of this frame's synthesis (not written unless asked)
};

// Radius of the key-coverage diagnostic, px.
constexpr double kCoverageRadius = 8.0;
// Ink distances are capped here (px): a stray further off counts this much.
constexpr double kInkDistanceCap = 32.0;
// The looseness divides by the keys' mutual ink distance, at least this (px),
// so that keys drawn on top of each other do not make it infinite.
constexpr double kMinKeyInkDistance = 0.5;

}  // namespace ib
