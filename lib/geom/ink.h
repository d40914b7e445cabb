// How much ink strokes put on a page, and how far one set's ink lies from
// another's: the ink diagnostics of the metrics report (docs/metrics.md,
// ink_ratio and looseness) and the candidates' ink offset (docs/method.md).
#pragma once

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
