#include "io/svg_writer.h"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <vector>

#include "core/number_format.h"
#include "core/text.h"
#include "io/color_parse.h"

namespace ib {

namespace {

// A stroke's widths as written: to 3 decimals, at most kMaxStrokeWidth (the
// readers' limit: thickness 1e6 x pressure 1e6 would be written as a width
// no reader accepts). Runs, mean widths and data-widths are all computed
// from these, so a frame read back and written again gives the same bytes.
std::vector<double> written_widths(const Stroke& s) {
    std::vector<double> w(s.size());
    for (size_t i = 0; i < s.size(); ++i) {
        const std::string text = format_fixed(std::min(s.width(i), kMaxStrokeWidth), 3);
        std::from_chars(text.data(), text.data() + text.size(), w[i]);
    }
    return w;
}

// SVG has one width per path: a stroke whose width varies along it
// (pressure, thickness map) is written as runs of points whose widths stay
// within 20% of the run's first, each run with its mean width, sharing end
// points with the next run.
std::vector<std::pair<size_t, size_t>> width_runs(const std::vector<double>& w) {
    std::vector<std::pair<size_t, size_t>> runs;
    size_t a = 0;
    for (size_t i = 1; i < w.size(); ++i) {
        if (std::fabs(w[i] - w[a]) > 0.2 * w[a] + 0.1) {
            runs.emplace_back(a, i);
            a = i;
        }
    }
    if (runs.empty() || a + 1 < w.size()) runs.emplace_back(a, w.size() - 1);
    return runs;
}

// Provenance, colour and, when the widths vary, every point's width (so a
// frame read back as a key has the same widths).
std::string stroke_attributes(const Stroke& s, const std::vector<double>& w) {
    std::string attrs;
    if (s.from.key >= 0)
        attrs += " data-key=\"" + std::to_string(s.from.key) + "\" data-key-stroke=\"" +
                 std::to_string(s.from.key_stroke) + "\" data-candidate=\"" + std::to_string(s.from.candidate) + "\"";
    attrs += " stroke=\"" + format_color(Color{s.color.r, s.color.g, s.color.b, 255}) + "\"";
    if (s.color.a != 255) attrs += " stroke-opacity=\"" + format_fixed(s.color.a / 255.0, 4) + "\"";
    if (std::any_of(w.begin(), w.end(), [&](double x) { return x != w[0]; })) {
        attrs += " data-widths=\"";
        for (size_t i = 0; i < w.size(); ++i) attrs += (i ? " " : "") + format_fixed(w[i], 3);
        attrs += "\"";
    }
    return attrs;
}

// One run's stroke-width and path data.
std::string run_path(const Stroke& s, const std::vector<double>& widths, size_t from, size_t to) {
    double w = 0;
    for (size_t i = from; i <= to; ++i) w += widths[i];
    w /= double(to - from + 1);
    std::string o = "stroke-width=\"";
    append_fixed(o, w, 3);
    o += "\" d=\"M";
    for (size_t i = from; i <= to; ++i) {
        if (i == from + 1) o += " L";
        o += ' ';
        append_fixed(o, s.points[i].x, 3);
        o += ' ';
        append_fixed(o, s.points[i].y, 3);
    }
    if (to == from) o += " Z";
    o += '"';
    return o;
}

std::string stroke_element(const Stroke& s) {
    const std::vector<double> w = written_widths(s);
    const auto runs = width_runs(w);
    const std::string attrs = stroke_attributes(s, w);
    if (runs.size() == 1)
        return "    <path data-id=\"" + std::to_string(s.id) + "\"" + attrs + " " + run_path(s, w, runs[0].first, runs[0].second) +
               "/>\n";
    std::string o = "    <g data-id=\"" + std::to_string(s.id) + "\"" + attrs + ">\n";
    for (const auto& [from, to] : runs) o += "      <path " + run_path(s, w, from, to) + "/>\n";
    return o + "    </g>\n";
}

}  // namespace

std::string drawing_to_svg(const Drawing& d, const FrameInfo& info) {
    const std::string w = format_shortest(d.width), h = format_shortest(d.height);
    std::string o;
    o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
         "\" data-frame=\"" + std::to_string(info.frame) + "\"";
    if (!info.review_reasons.empty()) {
        std::string reasons;
        for (const std::string& r : info.review_reasons) reasons += (reasons.empty() ? "" : ";") + r;
        o += " data-review=\"1\" data-review-reasons=\"" + xml_escaped(reasons) + "\"";
    }
    o += ">\n";
    for (size_t li = 0; li < d.layers.size(); ++li) {
        const Layer& l = d.layers[li];
        const LayerFrameInfo lf = info.layer(li);
        // An Inkscape layer with the layer's name, so Inkscape opens the frame with its layers.
        o += "  <g inkscape:groupmode=\"layer\" inkscape:label=\"" + xml_escaped(l.name) + "\" data-layer=\"" +
             std::to_string(li) + "\" data-name=\"";
        o += xml_escaped(l.name);
        o += "\" data-t=\"" + format_fixed(lf.t, 6) + "\"" + (lf.is_key ? " data-key=\"true\"" : "") +
             " fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
        for (const Stroke& s : l.strokes)
            if (!s.points.empty()) o += stroke_element(s);
        o += "  </g>\n";
    }
    o += "</svg>\n";
    return o;
}

}  // namespace ib
