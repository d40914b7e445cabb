// Consensus weights (docs/method.md, "Tight inbetweens"): under the share
// criterion a candidate's score C / C_0 is weighted by how close its key
// stroke lies to the other key's ink, so a middle frame's strokes gather
// where both keys drew.
#pragma once

#include <array>
#include <vector>

#include "synth/interval_layout.h"
#include "synth/selection_rule.h"

namespace ib {

// Once per interval: each key stroke's mean distance d to the other key's
// ink, both warped to the middle of the interval, turned into the weight
// max(floor, 1 / (1 + (d / consensus)²)); per side and key stroke. All 1
// when the rule's consensus scale is 0 or its criterion is not Share.
std::array<std::vector<double>, 2> consensus_weights(const IntervalLayout& layout, const SelectionRule& rule);

}  // namespace ib
