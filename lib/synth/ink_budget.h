// The ink budget (LengthBudget::Ink; docs/method.md, "The ink budget"):
// strokes that add up to L* may still render more or less ink than the keys,
// because they overlap each other less or more than each key's own strokes
// do, or their thickness (read from A*) is not what the keys' pressure gave
// them. Each part's strokes get one width factor that brings their rendered
// ink to the keys' interpolated ink I*. Geometry, and so every density
// measure, is left as Algorithm 1 picked it.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "geom/ink.h"
#include "geom/visibility.h"
#include "synth/interval_layout.h"

namespace ib {

class InkBudget {
public:
    // Stage 2 (once per interval): the pixel size each part is rendered at,
    // 2 px unless hostile widths need larger. An interval of more than
    // kInkSamples inbetweens (`frames`: all of them, whatever range is
    // written) has each key's ink measured at t = j / kInkSamples, j = 0..8,
    // and interpolated linearly between where it bends little (else the
    // span's frames are rendered; docs/method.md, "The ink budget").
    explicit InkBudget(const IntervalLayout& layout, size_t frames = 0);
    static constexpr int kInkSamples = 8;

    // Stage 3: each part's I* = (1 - t) I1(t) + t I2(t), the rendered ink of
    // its key strokes warped to t (`warped_keys`, per side and key stroke).
    // Measured at every frame of a short interval, at nine times of a long
    // one: a key warped far from its own pose can overlap itself more or
    // less than either end of the interval suggests (the flour sack's key 15
    // warped to t = 0 renders 41% more ink than at t = 1/4).
    // A part's key whose strokes all stay put (in no warp unit: no lattice,
    // or outside it) renders the same ink at every t: measured once, here.
    // `scratch` is the caller's canvas, reset for each render: its memory is
    // reused from frame to frame (one per thread). With stroke visibility,
    // `runs` (PreparedFrame::runs, per side) says what `warped_keys` were
    // cut to; such an interval's ink is rendered at every frame (what is
    // visible changes with t).
    std::vector<double> key_ink(double t, const std::vector<std::vector<Vec2>> warped_keys[2], InkCanvas& scratch,
                                const std::vector<VisibleRun>* runs = nullptr) const;

    // Stage 7b: the widths of strokes[first..] scaled by one factor so that
    // their rendered ink comes within 3% of `target` (at most two
    // corrections, the factor within [1/1.1, 1.1]). Returns their rendered
    // ink after it (estimated from the last one measured; 0 when there is
    // no target or no stroke).
    double match(size_t part, double target, std::vector<Stroke>& strokes, size_t first, InkCanvas& scratch) const;

private:
    double render_key(size_t part, int side, const std::vector<std::vector<Vec2>>& points, InkCanvas& canvas,
                      const std::vector<VisibleRun>* runs = nullptr) const;
    void sample_key_ink(InkCanvas& canvas);

    const IntervalLayout& layout_;
    std::vector<double> scale_;  // per part
    // Per part and side: the key's ink when its strokes stay put, else nullopt.
    std::vector<std::array<std::optional<double>, 2>> static_ink_;
    // Per part and side, in long intervals: the key's ink at t = j / kInkSamples,
    // and whether each span between two samples is interpolated (else rendered).
    struct SampledInk {
        std::vector<double> at;
        std::vector<char> linear;
    };
    std::vector<std::array<SampledInk, 2>> sampled_ink_;
};

}  // namespace ib
