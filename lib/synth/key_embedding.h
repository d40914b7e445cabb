// Key strokes in an interval's warp: embedded once, warped to any t (Sec. 3:
// key-1 strokes forward, key-2 strokes backward). The one place synthesis,
// held frames and the cross-fade baseline embed key strokes.
#pragma once

#include <string>
#include <vector>

#include "warp/stroke_binding.h"

namespace ib {

// A key stroke's embedding. A stroke in no unit follows the nearest unit,
// extrapolated, rather than stay at its key position while the drawing
// moves; with a lattice file (require_unit) points outside their lattice are
// an Input error naming `source` unless extrapolation is allowed.
Embedding embed_key_stroke(const IntervalWarp& reg, KeySide side, const Stroke& s, const std::string& source);
std::vector<Embedding> embed_key_strokes(const IntervalWarp& reg, KeySide side, const std::vector<Stroke>& strokes,
                                         const std::string& source);

// The embedded points at the frame warp's time.
void warp_embedded(const FrameWarp& frame_warp, const std::vector<Embedding>& embeddings,
                   std::vector<std::vector<Vec2>>& out);

}  // namespace ib
