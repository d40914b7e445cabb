// SVG transform lists (SVG 1.1 section 7.6) as 2x3 affine maps.
#pragma once

#include <optional>
#include <string_view>

#include "geom/stroke.h"

namespace ib {

// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

    Vec2 apply(const Vec2& p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    // this * o: apply o first, then this.
    Affine operator*(const Affine& o) const {
        return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d,
                b * o.c + d * o.d, a * o.e + c * o.f + e, b * o.e + d * o.f + f};
    }
    // Scale factor for lengths such as stroke-width: sqrt(|det|).
    double mean_scale() const;
};

// Parses a transform list; nullopt (with the byte offset) when malformed.
std::optional<Affine> parse_svg_transform(std::string_view s, size_t* error_offset = nullptr);

}  // namespace ib
