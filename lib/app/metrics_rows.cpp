#include "app/metrics_rows.h"

#include <algorithm>

namespace ib {

std::vector<MetricsRow> metrics_rows(const SequenceResult& result) {
    std::vector<MetricsRow> rows;
    for (const OutputFrame& f : result.frames) append_metrics_rows(f, rows);
    return rows;
}

void append_metrics_rows(const OutputFrame& f, std::vector<MetricsRow>& rows) {
    for (size_t l = 0; l < f.layers.size(); ++l) {
        const LayerFrame& lf = f.layers[l];
        if (!lf.has_metrics) continue;
        MetricsRow r;
        r.frame = f.info.frame;
        r.layer = int(l);
        r.layer_name = f.drawing.layers[l].name;
        r.interval = lf.interval;
        r.strokes = lf.metrics.strokes;
        r.length = lf.metrics.length;
        r.E_f = lf.metrics.E_f;
        r.E_p = lf.metrics.E_p;
        r.has_ink = true;  // key rows: the key itself (1, 0, 0)
        if (lf.registration) {
            r.has_registration = true;
            r.registration_mean = lf.registration->mean;
            r.registration_p95 = lf.registration->p95;
        }
        if (lf.state == LayerState::Key) {
            r.key = true;
            r.t = 1;
            r.L_star = r.length;
            r.median_length = r.key_median_length = lf.key_median_length;
            rows.push_back(r);
            continue;
        }
        r.t = lf.synthesis.t;
        r.L_star = lf.synthesis.L_star;
        r.E_s = lf.metrics.E_s;
        r.E_m = lf.metrics.E_m;
        r.E_d = lf.E_d;
        r.key_coverage = lf.synthesis.key_coverage;
        const std::vector<double>& parts = lf.synthesis.part_coverage;
        r.part_coverage_min = parts.empty() ? r.key_coverage : *std::min_element(parts.begin(), parts.end());
        r.median_length = lf.synthesis.median_length;
        r.key_median_length = lf.synthesis.key_median_length;
        r.ink_ratio = lf.synthesis.ink_ratio;
        r.ink_distance = lf.synthesis.ink_distance;
        r.looseness = lf.synthesis.looseness;
        r.synthesis_ms = lf.synthesis.seconds * 1e3;
        r.review = lf.review.flagged();
        r.review_reasons = lf.review.text();
        rows.push_back(r);
    }
}

}  // namespace ib
