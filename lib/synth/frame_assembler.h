// Stage 7: a frame's output strokes (Ŝ), each with its thickness read from
// its part's interpolated thickness map, its candidate and its reference
// flow (Sec. 4.2).
#pragma once

#include <vector>

#include "density/density_map.h"
#include "geom/visibility.h"
#include "synth/frame_synthesis.h"
#include "synth/interval_layout.h"

namespace ib {

// What a part's output strokes are read from at one frame.
struct PartMaps {
    const DensityMap* target = nullptr;     // the part's D* before synthesis
    const DensityMap* attribute = nullptr;  // its thickness map A* (thickness × density)
};

class FrameAssembler {
public:
    // The warps at this frame and at the previous one (the first key for the
    // first inbetween): the reference flow is the warp's motion of a
    // candidate between them (the key fade is the stroke's own motion, not
    // the contour's).
    // `runs`: per side and key stroke, what is visible at this frame
    // (PreparedFrame::runs; empty: everything), cutting the key stroke's
    // pressure and the flow as the candidate's points are cut.
    FrameAssembler(const IntervalLayout& layout, const FrameWarp& now, const FrameWarp& before,
                   const std::vector<VisibleRun> (&runs)[2])
        : layout_(layout), now_(now), before_(before), runs_(runs) {}

    // Appends candidate g's stroke with points `points` (as warped, or as
    // perturbed by β when `kept`) to `out`: thickness per point A*/D* (the
    // key stroke's where D* vanishes) times the key stroke's pressure.
    void emit(const PartMaps& maps, size_t g, const std::vector<Vec2>& points, bool kept,
              FrameSynthesis& out) const;

private:
    const IntervalLayout& layout_;
    const FrameWarp& now_;
    const FrameWarp& before_;
    const std::vector<VisibleRun> (&runs_)[2];
};

}  // namespace ib
