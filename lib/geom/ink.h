// How much ink strokes put on a page, and how far one set's ink lies from
// another's: the ink diagnostics of the metrics report (docs/metrics.md,
// ink_ratio and looseness) and the candidates' ink offset (docs/method.md).
#pragma once

#include <memory>
#include <vector>

#include "geom/proximity.h"
#include "geom/stroke.h"

namespace ib {

// Rendered ink: the strokes rasterized on 1-px pixels (times `scale`) with
// their widths (thickness x pressure) and opacity (colour alpha), each stroke
// the union of its round-capped segments with anti-aliased edges, composited
// "over" one another so that overlaps saturate as in any renderer. Returns
// the summed darkness (alpha) in canvas px², whatever the scale. Pixels are
// kept in sparse tiles, so strokes far off the canvas cost only their ink.
double rendered_ink(const std::vector<const Stroke*>& strokes, double scale = 1.0);

// The same rendering one stroke at a time, for budgets that watch the ink
// grow (docs/method.md, "The ink budget"): add() composites a stroke, its
// widths times `width_scale`, and returns the ink it added. With a
// `tolerance` (px), points within it of the line through their neighbours
// (and widths within it) are dropped first: fewer segments, about the same ink.
class InkCanvas {
public:
    explicit InkCanvas(double scale = 1.0, double tolerance = 0.0);
    ~InkCanvas();
    InkCanvas(const InkCanvas&) = delete;
    InkCanvas& operator=(const InkCanvas&) = delete;
    // A blank canvas again, as InkCanvas(scale, tolerance) would be, that
    // keeps the memory of its pixels: the same ink, without the allocations.
    void reset(double scale = 1.0, double tolerance = 0.0);
    // Blank, and the pixels' memory given back (between frames, so that
    // what a frame's renders hold does not add to the run's peak).
    void release();
    double add(const Stroke& s, double width_scale = 1.0);
    // The stroke drawn along `points` instead of its own (as many: a warped copy).
    double add(const Stroke& s, const std::vector<Vec2>& points);
    // The sum of what add() returned (in the order added).
    double ink() const { return ink_; }
    // The same ink summed pixel by pixel, tile by tile in a fixed order:
    // what rendered_ink returns.
    double summed_ink() const;

private:
    double add_along(const Stroke& s, const std::vector<Vec2>& points, double width_scale);
    struct Pixels;
    double scale_, tolerance_;
    std::unique_ptr<Pixels> pixels_;
    double ink_ = 0;
};

// The scale at which rendered_ink of these strokes touches at most about
// `max_pixels` pixels (1 when they fit): hostile widths cannot make the
// diagnostic the run's cost.
double ink_scale_for(const std::vector<const Stroke*>& strokes, double max_pixels);

// Mean distance of the polylines' ink (arc length sampled every `step` px,
// weighted by length) to the nearest ink of `index`, each distance capped at
// the index's radius. 0 when the polylines have no length.
double mean_ink_distance(const std::vector<const std::vector<Vec2>*>& polylines, const SegmentIndex& index,
                         double step = 1.0);

}  // namespace ib
