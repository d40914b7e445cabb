// Synthesis of all inbetween frames of one layer between two keys: target
// density and thickness maps (Sec. 3.2), Algorithm 1 (Sec. 3.3) and the
// temporal strategy (Sec. 3.4) carried from frame to frame.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "density/density_map.h"
#include "synth/candidates.h"
#include "synth/selection.h"
#include "synth/strategy.h"
#include "warp/warp.h"

namespace ib {

// Which implementation of Algorithm 1 runs: the incremental one, or the
// naive reference (full recomputation after every pick; benchmark only).
enum class Selection { Exact, Batched, Naive };

// Where density maps and covered densities are computed.
enum class Backend { Cpu, Gl };

struct SynthesisParams {
    Backend backend = Backend::Cpu;
    DensityParams density;
    CandidateParams candidates;
    Strategy strategy;
    Selection selection = Selection::Exact;
    BatchParams batch;  // γ, ω of Algorithm 2
    SelectionRule rule;  // criterion and length budget of Algorithm 1 (exact selection)
    // Near a key, that key's candidates approach their key stroke: a candidate
    // is K + a (S' - K) with a = min(1, d / key_fade), d the time to its key
    // (t for key 1, 1 - t for key 2), so frames meet their keys without a jump
    // (docs/method.md). 0: the paper's fixed candidates.
    double key_fade = 0.25;
};

// One key's layer as synthesis sees it: its (prepared) strokes and their
// candidates, both in that key's configuration.
struct KeyLayerInput {
    int key_index = 0;
    std::string source;  // where the key came from, for error messages
    const std::vector<Stroke>* strokes = nullptr;
    const std::vector<Candidate>* candidates = nullptr;
};

// How the interval is registered: the warp, which unit each key stroke (by
// id) follows on each side (strokes not listed: the warp chooses), and
// whether key-stroke points may lie outside their lattice (then
// extrapolated) or are an error.
struct IntervalWarp {
    const Warp* warp = nullptr;
    std::map<int, int> stroke_unit[2];
    bool allow_outside = false;
    // Strokes not listed must lie in some unit (lattice files); when false
    // they may follow none and stay put (Frite's unregistered strokes).
    bool require_unit = false;

    int unit_for(KeySide side, int stroke_id) const {
        const auto& m = stroke_unit[int(side)];
        auto it = m.find(stroke_id);
        return it == m.end() ? kAnyUnit : it->second;
    }
};

// Identifies a candidate of an interval: its side and index in that side's list.
struct CandidateRef {
    KeySide side = KeySide::First;
    int index = 0;
    int key_stroke = 0;  // index of its key stroke among that key's prepared strokes
    bool operator==(const CandidateRef& o) const { return side == o.side && index == o.index; }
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
    double max_candidate_length = 0;     // longest candidate at this frame
    double min_candidate_length = 0;     // shortest candidate at this frame
    // Diagnostics (docs/metrics.md): key coverage is the share of both keys'
    // points, warped to t and weighted by 1 - t and t, within
    // kCoverageRadius of a synthesized stroke; per part likewise.
    double key_coverage = 1;
    std::vector<double> part_coverage;
    double median_length = 0;            // median L of the frame's strokes
    double key_median_length = 0;        // (1-t) median L(S1) + t median L(S2), at t
    double seconds = 0;                  // wall time of this frame's synthesis (not written unless asked)
};

// Radius of the key-coverage diagnostic, px.
constexpr double kCoverageRadius = 8.0;

// Synthesizes the frames at interpolation times `times` (each in (0, 1)), in
// order; `seed` keys every random decision of this interval and layer.
// Each part (the key strokes that follow one warp unit: a Frite group, a
// lattice of a multi-lattice file) is synthesized on its own, with its own
// D*, L* and L*_{1/2}, as the paper's layers are (Sec. 5, Fig. 13); the frame
// is their union. Key strokes in no unit follow the nearest one.
std::vector<FrameSynthesis> synthesize_interval(const KeyLayerInput& first, const KeyLayerInput& second,
                                                const IntervalWarp& registration, const GridSpec& grid,
                                                const std::vector<double>& times, const SynthesisParams& params,
                                                uint64_t seed, SynthesisProfile* profile = nullptr,
                                                DensityEngine* engine = nullptr);

}  // namespace ib
