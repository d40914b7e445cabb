// One 2-D affine map for the whole project: SVG transforms (io/svg_transform)
// and the global alignment of automatic registration (warp/registration).
#pragma once

#include "geom/stroke.h"

namespace ib {

// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)): the
// linear part M = [a c; b d] and the translation (e, f).
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

    // M and t given row by row: M = [m00 m01; m10 m11].
    static Affine from_rows(double m00, double m01, double m10, double m11, Vec2 t) {
        return {m00, m10, m01, m11, t.x, t.y};
    }
    Vec2 apply(const Vec2& p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    Vec2 operator()(const Vec2& p) const { return apply(p); }
    // M p, without the translation.
    Vec2 linear(const Vec2& p) const { return {a * p.x + c * p.y, b * p.x + d * p.y}; }
    Vec2 translation() const { return {e, f}; }
    // this * o: apply o first, then this.
    Affine operator*(const Affine& o) const {
        return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d,
                b * o.c + d * o.d, a * o.e + c * o.f + e, b * o.e + d * o.f + f};
    }
    // Scale factor for lengths such as stroke-width: sqrt(|det M|).
    double mean_scale() const;
};

}  // namespace ib
