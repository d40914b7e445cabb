// How an interval's key strokes are registered: which warp unit each stroke
// follows on each side, and whether its points may lie outside that unit.
// One description, held by a scene's interval (app/scene.h) and by what
// synthesis sees of it (synth/interval_layout.h).
#pragma once

#include <map>

#include "warp/warp.h"

namespace ib {

// Which warp unit each key stroke (by id) follows on each side (strokes not
// listed: the warp chooses), and whether key-stroke points may lie outside
// their lattice (then extrapolated) or are an error.
struct StrokeBinding {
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

// How the interval is registered: its warp and its stroke binding.
struct IntervalWarp : StrokeBinding {
    const Warp* warp = nullptr;
};

}  // namespace ib
