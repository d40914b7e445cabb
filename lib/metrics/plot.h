// An SVG figure of metrics over time, one curve per strategy (like the left
// column of the paper's Fig. 10): a panel per metric.
#pragma once

#include <string>
#include <vector>

#include "metrics/report.h"

namespace ib {

struct PlotSeries {
    std::string label;
    std::vector<MetricsRow> rows;      // inbetween rows; x = frame
    std::vector<MetricsRow> key_rows;  // key rows: the pop into each key
};

// Panels E_f, E_p, E_s, E_m (normalized by its maximum over all series, as the
// paper does) and E_d. Deterministic output.
std::string metrics_plot_svg(const std::vector<PlotSeries>& series, const std::string& title);

}  // namespace ib
