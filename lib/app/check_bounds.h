// `check --bounds`: bounds on a run's metrics (a bounds file, docs/check.md;
// the bundled samples' bounds.json is the model), checked apart from the
// files' comparison.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "metrics/report.h"

namespace ib {

// Bounds on a run's metrics (a bounds file: docs/check.md); absent members
// are not checked.
struct MetricsBounds {
    std::optional<long> frames, inbetween_rows, key_rows;
    std::optional<long> review_max;  // the most frames the review may flag (docs/metrics.md, "Review")
    std::optional<double> E_d_max, E_f_mean_max, key_coverage_min, part_coverage_min;
    std::optional<std::pair<double, double>> ink_ratio_range;
};
MetricsBounds parse_metrics_bounds(const std::string& text, const std::string& path);

struct BoundCheck {
    std::string name;    // e.g. "E_d_max"
    bool ok = true;
    std::string detail;  // the run's value against the bound
};
std::vector<BoundCheck> check_bounds(const MetricsBounds& bounds, const std::vector<MetricsRow>& rows,
                                     size_t frame_count);

}  // namespace ib
