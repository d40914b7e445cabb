#include "io/svg_length.h"

#include <charconv>
#include <cmath>
#include <string>

#include "core/text.h"

namespace ib {

// px per unit; 0 for a unit SVG lengths do not take here.
static double px_per_unit(std::string_view unit, const LengthContext& c) {
    if (unit == "px") return 1;
    if (unit == "in") return 96;
    if (unit == "cm") return 96 / 2.54;
    if (unit == "mm") return 96 / 25.4;
    if (unit == "Q") return 96 / 101.6;
    if (unit == "pt") return 96.0 / 72;
    if (unit == "pc") return 16;
    if (unit == "em") return c.font_size;
    if (unit == "ex" || unit == "ch") return c.font_size / 2;
    if (unit == "rem") return c.root_font_size;
    if (unit == "%") return c.percent_of / 100;
    return 0;
}

Parsed<double> parse_svg_length(std::string_view text, const LengthContext& context) {
    const std::string_view s = trim_blanks(text);
    const size_t at = size_t(s.data() - text.data());  // offsets in `text`
    const char* b = s.data();
    const char* end = s.data() + s.size();
    if (!s.empty() && *b == '+') ++b;
    double v = 0;
    auto r = std::from_chars(b, end, v);
    if (r.ec != std::errc() || !std::isfinite(v)) return ParseError{at, "expected a finite number"};
    const std::string_view unit(r.ptr, size_t(end - r.ptr));
    if (unit.empty()) return v;
    const double scale = px_per_unit(unit, context);
    const size_t unit_at = at + size_t(r.ptr - s.data());
    if (!(scale > 0)) return ParseError{unit_at, "not a unit of length here: \"" + std::string(unit) + "\""};
    if (!std::isfinite(v * scale)) return ParseError{at, "too large"};
    return v * scale;
}

Parsed<std::vector<double>> parse_number_list(std::string_view s) {
    std::vector<double> out;
    size_t i = 0;
    while (true) {
        while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == ',')) ++i;
        if (i >= s.size()) return out;
        double v = 0;
        const size_t from = s[i] == '+' ? i + 1 : i;
        auto r = std::from_chars(s.data() + from, s.data() + s.size(), v);
        if (r.ec != std::errc() || !std::isfinite(v)) return {ParseError{i, "expected a finite number"}, out};
        out.push_back(v);
        i = size_t(r.ptr - s.data());
    }
}

}  // namespace ib
