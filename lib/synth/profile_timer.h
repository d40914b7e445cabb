// Charges elapsed wall time to the fields of a SynthesisProfile; does nothing
// without a profile.
#pragma once

#include <chrono>

#include "synth/selection.h"

namespace ib {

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
