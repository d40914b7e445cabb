#include "metrics/plot.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/number_format.h"
#include "core/text.h"

namespace ib {

namespace {

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f",
                          "#bcbd22", "#17becf"};

// A "nice" upper bound for an axis.
double nice_max(double v) {
    if (!(v > 0)) return 1;
    const double e = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (v <= m * e) return m * e;
    return 10 * e;
}

// The frames the series span, [f0, f1] with f1 > f0.
std::pair<long, long> frame_span(const std::vector<PlotSeries>& series) {
    long f0 = 0, f1 = 1;
    bool any = false;
    for (const PlotSeries& s : series)
        for (const MetricsRow& r : s.rows) {
            f0 = any ? std::min(f0, r.frame) : r.frame;
            f1 = any ? std::max(f1, r.frame) : r.frame;
            any = true;
        }
    return {f0, f1 <= f0 ? f0 + 1 : f1};
}

// Each series' colour and label, in a column from (x, top).
std::string legend_svg(const std::vector<PlotSeries>& series, double x, double top) {
    std::string o;
    for (size_t s = 0; s < series.size(); ++s) {
        const double y = top + 20 + 18 * double(s);
        o += "  <line x1=\"" + format_fixed(x + 15, 1) + "\" y1=\"" + format_fixed(y, 1) + "\" x2=\"" +
             format_fixed(x + 40, 1) + "\" y2=\"" + format_fixed(y, 1) + "\" stroke=\"" + kColours[s % 10] +
             "\" stroke-width=\"2\"/>\n";
        o += "  <text x=\"" + format_fixed(x + 46, 1) + "\" y=\"" + format_fixed(y + 4, 1) + "\">" +
             xml_escaped(series[s].label) + "</text>\n";
    }
    return o;
}

}  // namespace

std::string metrics_plot_svg(const std::vector<PlotSeries>& series, const std::string& title) {
    struct Panel {
        const char* name;
        std::function<double(const MetricsRow&)> get;
        bool normalize;
        bool ink = false;  // an ink diagnostic: rows without one are left out
    };
    const std::vector<Panel> panels = {
        {"E_f flickering", [](const MetricsRow& r) { return r.E_f; }, false},
        {"E_p popping", [](const MetricsRow& r) { return r.E_p; }, false},
        {"E_s smoothness of stroke motion", [](const MetricsRow& r) { return r.E_s; }, false},
        {"E_m motion incoherence (normalized by its maximum)", [](const MetricsRow& r) { return r.E_m; }, true},
        {"E_d total density", [](const MetricsRow& r) { return r.E_d; }, false},
        {"ink ratio: rendered ink over the keys' (1: as dark as the keys)", [](const MetricsRow& r) { return r.ink_ratio; },
         false, true},
        {"looseness: distance to the keys' ink over theirs to each other", [](const MetricsRow& r) { return r.looseness; },
         false, true},
    };
    const auto [f0, f1] = frame_span(series);
    const double W = 720, ph = 150, left = 60, right = 170, top = 40, gap = 40;
    const double H = top + panels.size() * (ph + gap);
    const double pw = W - left - right;
    std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + format_fixed(W, 0) + "\" height=\"" + format_fixed(H, 0) +
         "\" viewBox=\"0 0 " + format_fixed(W, 0) + " " + format_fixed(H, 0) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
    o += "  <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o += "  <text x=\"" + format_fixed(left, 0) + "\" y=\"22\" font-size=\"14\">" + xml_escaped(title) + "</text>\n";
    for (size_t p = 0; p < panels.size(); ++p) {
        const Panel& panel = panels[p];
        const double y0 = top + p * (ph + gap) + 10;
        double vmax = 0;
        for (const PlotSeries& s : series)
            for (const MetricsRow& r : s.rows)
                if (!panel.ink || r.has_ink) vmax = std::max(vmax, panel.get(r));
        const double scale = panel.normalize && vmax > 0 ? 1.0 / vmax : 1.0;
        const double ymax = panel.normalize ? 1.0 : nice_max(vmax);
        o += "  <g>\n    <text x=\"" + format_fixed(left, 0) + "\" y=\"" + format_fixed(y0 - 4, 1) + "\">" + xml_escaped(panel.name) + "</text>\n";
        o += "    <rect x=\"" + format_fixed(left, 1) + "\" y=\"" + format_fixed(y0, 1) + "\" width=\"" + format_fixed(pw, 1) +
             "\" height=\"" + format_fixed(ph, 1) + "\" fill=\"none\" stroke=\"#999\"/>\n";
        for (int k = 0; k <= 4; ++k) {
            const double v = ymax * k / 4, y = y0 + ph - ph * k / 4;
            o += "    <text x=\"" + format_fixed(left - 6, 1) + "\" y=\"" + format_fixed(y + 4, 1) +
                 "\" text-anchor=\"end\">" + format_fixed(v, 3) + "</text>\n";
            if (k > 0 && k < 4)
                o += "    <line x1=\"" + format_fixed(left, 1) + "\" y1=\"" + format_fixed(y, 1) + "\" x2=\"" +
                     format_fixed(left + pw, 1) + "\" y2=\"" + format_fixed(y, 1) + "\" stroke=\"#eee\"/>\n";
        }
        for (int k = 0; k <= 4; ++k) {
            const long f = f0 + long(std::lround(double(f1 - f0) * k / 4));
            const double x = left + pw * double(f - f0) / double(f1 - f0);
            o += "    <text x=\"" + format_fixed(x, 1) + "\" y=\"" + format_fixed(y0 + ph + 14, 1) +
                 "\" text-anchor=\"middle\">" + std::to_string(f) + "</text>\n";
        }
        for (size_t s = 0; s < series.size(); ++s) {
            std::string pts;
            for (const MetricsRow& r : series[s].rows) {
                if (panel.ink && !r.has_ink) continue;
                const double x = left + pw * double(r.frame - f0) / double(f1 - f0);
                const double y = y0 + ph - ph * std::min(1.0, panel.get(r) * scale / ymax);
                pts += (pts.empty() ? "" : " ") + format_fixed(x, 2) + "," + format_fixed(y, 2);
            }
            o += "    <polyline fill=\"none\" stroke=\"" + std::string(kColours[s % 10]) + "\" stroke-width=\"1.5\" points=\"" +
                 pts + "\"/>\n";
        }
        o += "  </g>\n";
    }
    o += legend_svg(series, W - right, top);
    o += "</svg>\n";
    return o;
}

}  // namespace ib
