#include "io/svg_writer.h"

#include <algorithm>

#include "io/number_format.h"

namespace ib {

static void append_escaped(std::string& out, const std::string& s) {
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
}

std::string write_drawing_svg(const Drawing& d, const FrameInfo& info) {
    const std::string w = format_shortest(d.width), h = format_shortest(d.height);
    std::string o;
    o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
         "\" data-frame=\"" + std::to_string(info.frame) + "\">\n";
    for (size_t li = 0; li < d.layers.size(); ++li) {
        const Layer& l = d.layers[li];
        const LayerFrameInfo lf = info.layer(li);
        o += "  <g data-layer=\"" + std::to_string(li) + "\" data-name=\"";
        append_escaped(o, l.name);
        o += "\" data-t=\"" + format_fixed(lf.t, 6) + "\"" + (lf.is_key ? " data-key=\"true\"" : "") +
             " fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
        for (const Stroke& s : l.strokes) {
            if (s.points.empty()) continue;
            // SVG has one width per path: the stroke's mean drawn width.
            double mean_width = 0;
            for (size_t i = 0; i < s.size(); ++i) mean_width += s.width(i);
            mean_width /= double(s.size());
            o += "    <path data-id=\"" + std::to_string(s.id) + "\"";
            if (s.from.key >= 0)
                o += " data-key=\"" + std::to_string(s.from.key) + "\" data-key-stroke=\"" +
                     std::to_string(s.from.key_stroke) + "\" data-candidate=\"" + std::to_string(s.from.candidate) + "\"";
            o += " stroke=\"" + format_color(Color{s.color.r, s.color.g, s.color.b, 255}) + "\"";
            if (s.color.a != 255) o += " stroke-opacity=\"" + format_fixed(s.color.a / 255.0, 4) + "\"";
            o += " stroke-width=\"" + format_fixed(mean_width, 3) + "\" d=\"M";
            for (size_t i = 0; i < s.size(); ++i) {
                if (i == 1) o += " L";
                o += " " + format_fixed(s.points[i].x, 3) + " " + format_fixed(s.points[i].y, 3);
            }
            if (s.size() == 1) o += " Z";
            o += "\"/>\n";
        }
        o += "  </g>\n";
    }
    o += "</svg>\n";
    return o;
}

}  // namespace ib
