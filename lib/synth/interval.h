// Synthesis of all inbetween frames of one layer between two keys: target
// density and thickness maps (Sec. 3.2), Algorithm 1 (Sec. 3.3) and the
// temporal strategy (Sec. 3.4) carried from frame to frame.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "density/density_engine.h"
#include "synth/candidates.h"
#include "synth/frame_synthesis.h"
#include "synth/profile_timer.h"
#include "synth/synthesis_params.h"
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

// Which warp unit each key stroke (by id) follows on each side (strokes not
// listed: the warp chooses), and whether key-stroke points may lie outside
// their lattice (then extrapolated) or are an error. One description, held
// by a scene's interval (app/scene.h) and by what synthesis sees of it.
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

// Synthesizes the frames at interpolation times `times` (each in (0, 1)), in
// order; `seed` keys every random decision of this interval and layer.
// Each part (the key strokes that follow one warp unit: a Frite group, a
// lattice of a multi-lattice file) is synthesized on its own, with its own
// D*, L* and L*_{1/2}, as the paper's layers are (Sec. 5, Fig. 13); the frame
// is their union. Key strokes in no unit follow the nearest one.
// Called with each frame as it is finished: its index in `times`, its synthesis.
using FrameConsumer = std::function<void(size_t, FrameSynthesis&&)>;

// Frames one at a time, so a caller need not hold the interval's frames.
// With threads > 1 (the CPU engine, no profile), each frame's history-free
// work (warp, D*) is prepared on a second thread while the frame before it
// is synthesized; the frames are the same for any thread count.
void synthesize_interval(const KeyLayerInput& first, const KeyLayerInput& second, const IntervalWarp& registration,
                         const GridSpec& grid, const std::vector<double>& times, const SynthesisParams& params,
                         uint64_t seed, const FrameConsumer& consume, SynthesisProfile* profile = nullptr,
                         DensityEngine* engine = nullptr, int threads = 1);

// All frames, in order.
std::vector<FrameSynthesis> synthesize_interval(const KeyLayerInput& first, const KeyLayerInput& second,
                                                const IntervalWarp& registration, const GridSpec& grid,
                                                const std::vector<double>& times, const SynthesisParams& params,
                                                uint64_t seed, SynthesisProfile* profile = nullptr,
                                                DensityEngine* engine = nullptr, int threads = 1);

}  // namespace ib
