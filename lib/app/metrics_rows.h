// Metrics rows of a synthesized sequence (one per inbetween frame and layer).
#pragma once

#include <vector>

#include "app/sequence.h"
#include "metrics/report.h"

namespace ib {

// Requires frames computed with RunRequest::metrics.
std::vector<MetricsRow> metrics_rows(const SequenceResult& result);
// One frame's rows, appended (frames handed on by run_sequence's sink).
void append_metrics_rows(const OutputFrame& frame, std::vector<MetricsRow>& rows);

}  // namespace ib
