#include "io/scap.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/number_format.h"

namespace ib {
namespace {

// A line-by-line reader that names file:line in its errors.
class ScapParser {
public:
    ScapParser(const std::string& text, const std::string& filename) : text_(text), file_(filename) {}

    Drawing parse() {
        Drawing d;
        d.layers.emplace_back();
        d.layers[0].name = std::filesystem::path(file_).stem().string();
        if (!next_line()) fail("empty file: expected \"#width height\"");
        if (line_[0] != '#') fail("expected the canvas \"#width height\"");
        const std::vector<double> size = numbers(line_.substr(1), 2, "the canvas \"#width height\"");
        if (!(size[0] > 0 && size[1] > 0 && size[0] <= kMaxCanvasSize && size[1] <= kMaxCanvasSize))
            fail("expected the canvas \"#width height\" (each in (0, 1e6])");
        d.width = size[0];
        d.height = size[1];
        double thickness = 1.0;
        bool any_pressure = false;
        while (next_line()) {
            if (line_[0] == '@') thickness = width_value();
            else if (line_[0] == '{') read_stroke(d.layers[0], thickness, any_pressure);
            else if (line_[0] != '#') fail("expected \"{\", \"@thickness\" or a # comment");
        }
        if (!any_pressure)  // no pressure recorded: full width everywhere
            for (Stroke& s : d.layers[0].strokes) s.pressure.assign(s.size(), 1.0);
        return d;
    }

private:
    // The next non-blank line, trimmed, into line_; false at the end.
    bool next_line() {
        while (pos_ < text_.size()) {
            const size_t end = std::min(text_.find('\n', pos_), text_.size());
            std::string_view l(text_.data() + pos_, end - pos_);
            pos_ = end + 1;
            ++line_number_;
            while (!l.empty() && std::isspace(static_cast<unsigned char>(l.front()))) l.remove_prefix(1);
            while (!l.empty() && std::isspace(static_cast<unsigned char>(l.back()))) l.remove_suffix(1);
            if (!l.empty()) {
                line_ = l;
                return true;
            }
        }
        return false;
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw input_error({file_, line_number_, 0}, message);
    }

    // Exactly `count` finite numbers separated by blanks.
    std::vector<double> numbers(std::string_view s, size_t count, const char* what) const {
        std::vector<double> out;
        size_t i = 0;
        while (true) {
            while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
            if (i >= s.size()) break;
            double v = 0;
            const size_t from = s[i] == '+' ? i + 1 : i;
            auto r = std::from_chars(s.data() + from, s.data() + s.size(), v);
            if (r.ec != std::errc() || !std::isfinite(v) || out.size() == count)
                fail(std::string("expected ") + what);
            out.push_back(v);
            i = size_t(r.ptr - s.data());
        }
        if (out.size() != count) fail(std::string("expected ") + what);
        return out;
    }

    double width_value() const {
        const double w = numbers(line_.substr(1), 1, "\"@thickness\"")[0];
        if (!(w >= 0 && w <= kMaxStrokeWidth)) fail("thickness outside [0, 1e6]");
        return w;
    }

    void read_stroke(Layer& layer, double thickness, bool& any_pressure) {
        const int opened = line_number_;
        if (line_.size() > 1) fail("expected \"{\" alone on its line");
        Stroke s;
        s.id = int(layer.strokes.size());
        s.thickness = thickness;
        while (true) {
            if (!next_line()) throw input_error({file_, opened, 0}, "stroke block is not closed with \"}\"");
            if (line_[0] == '}') {
                if (line_.size() > 1) fail("expected \"}\" alone on its line");
                break;
            }
            if (line_[0] == '#') continue;  // "#stroke_id cluster_id": ids are renumbered in order
            if (line_[0] == '@') {
                s.thickness = width_value();
                continue;
            }
            const std::vector<double> p = numbers(line_, 3, "a point \"x y pressure\"");
            if (!(std::fabs(p[0]) <= kMaxCoordinate && std::fabs(p[1]) <= kMaxCoordinate))
                fail("coordinates beyond ±1e7 px");
            if (!(p[2] >= 0 && p[2] <= 1e6)) fail("pressure outside [0, 1e6]");
            s.points.emplace_back(p[0], p[1]);
            s.pressure.push_back(p[2]);
            any_pressure = any_pressure || p[2] > 0;
        }
        if (s.points.empty()) return;  // an empty block draws nothing
        layer.strokes.push_back(std::move(s));
    }

    const std::string& text_;
    std::string file_;
    size_t pos_ = 0;
    int line_number_ = 0;
    std::string_view line_;
};

}  // namespace

Drawing parse_drawing_scap(const std::string& text, const std::string& filename, Warnings& warnings) {
    Drawing d = ScapParser(text, filename).parse();
    if (d.layers[0].strokes.empty()) warnings.add("no-strokes", filename + ": the sketch has no strokes");
    return d;
}

std::string drawing_to_scap(const Drawing& d) {
    std::string o = "#" + format_shortest(d.width) + "\t" + format_shortest(d.height) + "\n";
    // A sketch whose pressures are all 0 reads back at full width (the
    // format's "no pressure recorded"): such strokes are written as
    // thickness 0 at pressure 1, which reads back as drawn.
    bool any_pressure = false;
    for (const Layer& l : d.layers)
        for (const Stroke& s : l.strokes)
            for (size_t i = 0; i < s.size(); ++i) any_pressure = any_pressure || s.pressure.empty() || s.pressure[i] > 0;
    int id = 0;
    for (size_t li = 0; li < d.layers.size(); ++li) {
        for (const Stroke& s : d.layers[li].strokes) {
            if (s.points.empty()) continue;
            o += "{\n\t#" + std::to_string(id++) + "\t" + std::to_string(li) + "\n";
            o += "\t@" + format_shortest(any_pressure ? s.thickness : 0.0) + "\n";
            for (size_t i = 0; i < s.size(); ++i)
                o += "\t" + format_fixed(s.points[i].x, 3) + "\t" + format_fixed(s.points[i].y, 3) + "\t" +
                     format_shortest(!any_pressure || s.pressure.empty() ? 1.0 : s.pressure[i]) + "\n";
            o += "}\n";
        }
    }
    return o;
}

}  // namespace ib
