// Metrics rows of a synthesized sequence (one per inbetween frame and layer).
#pragma once

#include <vector>

#include "app/sequence.h"
#include "metrics/report.h"

namespace ib {

// Requires a result computed with RunOptions::metrics.
std::vector<MetricsRow> metrics_rows(const SequenceResult& result);

}  // namespace ib
