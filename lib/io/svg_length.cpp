#include "io/svg_length.h"

#include <charconv>
#include <cmath>
#include <string>

namespace ib {

static std::string_view trimmed(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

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

std::optional<double> parse_svg_length(std::string_view text, const LengthContext& context) {
    const std::string_view s = trimmed(text);
    const char* b = s.data();
    const char* end = s.data() + s.size();
    if (!s.empty() && *b == '+') ++b;
    double v = 0;
    auto r = std::from_chars(b, end, v);
    if (r.ec != std::errc() || !std::isfinite(v)) return std::nullopt;
    const std::string_view unit(r.ptr, size_t(end - r.ptr));
    if (unit.empty()) return v;
    const double scale = px_per_unit(unit, context);
    if (!(scale > 0) || !std::isfinite(v * scale)) return std::nullopt;
    return v * scale;
}

}  // namespace ib
