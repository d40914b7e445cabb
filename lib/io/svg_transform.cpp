#include "io/svg_transform.h"

#include <charconv>
#include <cmath>
#include <string>

namespace ib {

Parsed<Affine> parse_svg_transform(std::string_view s) {
    size_t i = 0;
    auto space = [&] {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    };
    auto sep = [&] {
        space();
        if (i < s.size() && s[i] == ',') ++i;
        space();
    };
    auto fail = [&](const char* what) -> Parsed<Affine> { return ParseError{i, what}; };
    Affine m;
    space();
    while (i < s.size()) {
        size_t n0 = i;
        while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
        const std::string name(s.substr(n0, i - n0));
        space();
        if (i >= s.size() || s[i] != '(') {
            i = n0;
            return fail("expected a transform: matrix, translate, scale, rotate, skewX or skewY and \"(\"");
        }
        ++i;
        double v[6];
        int count = 0;
        space();
        while (i < s.size() && s[i] != ')') {
            if (count == 6) return fail("more than 6 numbers");
            const size_t from = (s[i] == '+') ? i + 1 : i;
            auto r = std::from_chars(s.data() + from, s.data() + s.size(), v[count]);
            if (r.ec != std::errc() || !std::isfinite(v[count])) return fail("expected a finite number");
            i = size_t(r.ptr - s.data());
            ++count;
            sep();
        }
        if (i >= s.size()) return fail("expected \")\"");
        ++i;  // ')'
        Affine t;
        if (name == "matrix" && count == 6) {
            t = {v[0], v[1], v[2], v[3], v[4], v[5]};
        } else if (name == "translate" && (count == 1 || count == 2)) {
            t.e = v[0];
            t.f = count == 2 ? v[1] : 0;
        } else if (name == "scale" && (count == 1 || count == 2)) {
            t.a = v[0];
            t.d = count == 2 ? v[1] : v[0];
        } else if (name == "rotate" && (count == 1 || count == 3)) {
            const double r = v[0] * M_PI / 180.0, cs = std::cos(r), sn = std::sin(r);
            Affine rot{cs, sn, -sn, cs, 0, 0};
            if (count == 3) {
                Affine to{1, 0, 0, 1, v[1], v[2]}, back{1, 0, 0, 1, -v[1], -v[2]};
                t = to * rot * back;
            } else {
                t = rot;
            }
        } else if (name == "skewX" && count == 1) {
            t.c = std::tan(v[0] * M_PI / 180.0);
        } else if (name == "skewY" && count == 1) {
            t.b = std::tan(v[0] * M_PI / 180.0);
        } else {
            i = n0;
            return fail("unknown transform or wrong number of arguments");
        }
        m = m * t;
        sep();
    }
    return m;
}

}  // namespace ib
