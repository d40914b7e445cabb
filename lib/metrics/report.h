// The metrics report: one CSV row per synthesized (frame, layer), and
// summary statistics (docs/metrics.md).
#pragma once

#include <string>
#include <vector>

namespace ib {

struct MetricsRow {
    long frame = 0;
    int layer = 0;
    std::string layer_name;
    int interval = 0;
    double t = 0;
    size_t strokes = 0;
    double length = 0;  // L(Ŝ_t), px
    double L_star = 0;  // L*, px
    double E_f = 0, E_p = 0, E_s = 0, E_m = 0, E_d = 0;
    // Fidelity diagnostics (docs/metrics.md): share of the keys' ink (warped
    // to t, weighted by 1 - t and t) near a synthesized stroke, and the
    // frame's median stroke length against the keys' interpolated median.
    double key_coverage = 1;
    // The least of the same share taken part by part (docs/method.md,
    // "Synthesis": parts): a group the frame dropped shows here even when
    // the rest of the drawing keeps key_coverage high.
    double part_coverage_min = 1;
    double median_length = 0, key_median_length = 0;
    // Ink diagnostics: rendered ink over the keys' interpolated ink, and the
    // distance of the frame's ink to the keys' ink, in px and relative to
    // the keys' distance to each other (key rows: 1, 0, 0).
    // Rows that were not synthesized (evaluate's cross-fade) have none.
    bool has_ink = false;
    double ink_ratio = 1, ink_distance = 0, looseness = 0;
    bool key = false;  // a key frame's row: the pop from the last inbetween into it
    // The interval's automatic registration (app/auto_register), when it ran:
    // the residual of the fitted lattice if used, else of the keys in place.
    bool has_registration = false;
    double registration_mean = 0, registration_p95 = 0;
    // The review (app/review.h): flagged, and its reasons joined by ';'.
    bool review = false;
    std::string review_reasons;
    double synthesis_ms = 0;
};

// RFC 4180 CSV with a header line; numbers with 6 decimals. The
// synthesis_ms column only with `timings` (timings are not reproducible).
std::string metrics_csv(const std::vector<MetricsRow>& rows, bool timings);

struct Summary {
    double mean = 0, median = 0, p95 = 0, max = 0;
    size_t count = 0;
};
// Mean, median, 95th percentile (nearest rank) and maximum.
Summary summarize(std::vector<double> values);

}  // namespace ib
