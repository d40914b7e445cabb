#include <catch2/catch.hpp>

#include "geom/affine.h"

using namespace ib;

TEST_CASE("affine maps compose, split into linear part and translation, and scale lengths", "[geom][affine]") {
    const Affine rotate = Affine::from_rows(0, -1, 1, 0, {0, 0});  // 90 degrees
    const Affine shift{1, 0, 0, 1, 10, 5};
    const Vec2 p(2, 3);
    CHECK(rotate(p) == Vec2(-3, 2));
    CHECK((shift * rotate)(p) == Vec2(7, 7));  // rotate first
    CHECK((rotate * shift)(p) == Vec2(-8, 12));
    const Affine m = Affine::from_rows(2, 1, 0, 3, {4, -1});
    CHECK(m.linear(p) == Vec2(7, 9));
    CHECK(m.translation() == Vec2(4, -1));
    CHECK(m(p) == m.linear(p) + m.translation());
    CHECK(m.mean_scale() == Approx(std::sqrt(6.0)));
    CHECK(Affine{}.mean_scale() == 1.0);
}
