// Where synthesis time goes (SynthesisProfile, the rows of the paper's
// Table 2) and the timer that charges elapsed wall time to its fields (it
// does nothing without a profile).
#pragma once

#include <chrono>
#include <cstddef>

namespace ib {

// Where a frame's synthesis time goes (the rows of the paper's Table 2), in
// seconds, accumulated over frames. Filled only when a profile is passed.
struct SynthesisProfile {
    double warping = 0;           // S_k(t): warping & resampling of key strokes and candidates
    double key_ink = 0;           // I*: the keys' rendered ink at t (LengthBudget::Ink)
    double target_density = 0;    // D*(t): stamping D_1, D_2, thickness maps, blending
    double stroke_densities = 0;  // C(S') of every candidate: point index and initial sums
    double selection = 0;         // arg-max picks (and the strategy's bookkeeping)
    double density_update = 0;    // D* -= D_Ŝ and the C(S') it changes
    double ink_budget = 0;        // the ink budget's rendered ink (LengthBudget::Ink)
    double assembly = 0;          // output strokes, thickness lookups, reference flow, histories
    double diagnostics = 0;       // key coverage (overall, per part) and median lengths
    double review = 0;            // the review's signals (synth/frame_review.h)
    double other = 0;             // the rest: frame bookkeeping between the stages
    size_t frames = 0, picks = 0;
};


class PhaseTimer {
public:
    explicit PhaseTimer(SynthesisProfile* profile) : profile_(profile) {
        if (profile_) last_ = std::chrono::steady_clock::now();
    }
    // Adds the time since the previous call (or construction) to `field`.
    void charge(double SynthesisProfile::*field) {
        if (!profile_) return;
        const auto now = std::chrono::steady_clock::now();
        profile_->*field += std::chrono::duration<double>(now - last_).count();
        last_ = now;
    }

private:
    SynthesisProfile* profile_;
    std::chrono::steady_clock::time_point last_;
};

}  // namespace ib
