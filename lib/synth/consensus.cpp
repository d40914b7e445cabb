#include "synth/consensus.h"

#include <algorithm>

#include "geom/ink.h"
#include "geom/proximity.h"
#include "synth/key_embedding.h"

namespace ib {

std::array<std::vector<double>, 2> consensus_weights(const IntervalLayout& layout, const SelectionRule& rule) {
    std::array<std::vector<double>, 2> weight;
    for (int k = 0; k < 2; ++k) weight[size_t(k)].assign(layout.key_strokes(k).size(), 1.0);
    if (!(rule.consensus > 0) || rule.criterion != CoverageCriterion::Share) return weight;
    const std::unique_ptr<FrameWarp> middle = layout.warp().at(0.5);
    std::vector<std::vector<Vec2>> warped[2];
    std::vector<const std::vector<Vec2>*> lines[2];
    for (int k = 0; k < 2; ++k) {
        warp_embedded(*middle, layout.key(k).stroke_embeddings, warped[k]);
        for (const auto& w : warped[k]) lines[k].push_back(&w);
    }
    for (int k = 0; k < 2; ++k) {
        const SegmentIndex other(lines[1 - k], kInkDistanceCap, 4.0);
        for (size_t i = 0; i < warped[k].size(); ++i) {
            const double d = mean_ink_distance({&warped[k][i]}, other) / rule.consensus;
            weight[size_t(k)][i] = std::max(rule.consensus_floor, 1 / (1 + d * d));
        }
    }
    return weight;
}

}  // namespace ib
