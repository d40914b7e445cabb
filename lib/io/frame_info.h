// What a synthesized frame is, beside its drawing: its number and, per
// layer, its interpolation time and whether it shows a key. Written into
// frame files (JSON "frame" members, SVG data- attributes: docs/formats.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ib {

struct LayerFrameInfo {
    double t = 0;         // interpolation time within the layer's interval
    bool is_key = false;  // the layer shows one of its keys, verbatim
};

struct FrameInfo {
    long frame = 0;
    std::vector<LayerFrameInfo> layers;  // one per drawing layer (missing: t = 0, not a key)
    // The review's reasons (app/review.h), e.g. "ghosting=14 px"; empty
    // when it flagged nothing.
    std::vector<std::string> review_reasons;
    LayerFrameInfo layer(size_t i) const { return i < layers.size() ? layers[i] : LayerFrameInfo{}; }
};

}  // namespace ib
