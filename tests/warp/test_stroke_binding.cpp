#include <catch2/catch.hpp>

#include "warp/stroke_binding.h"

using namespace ib;

TEST_CASE("a stroke binding names each listed stroke's unit per side and lets the warp choose the rest",
          "[warp][binding]") {
    StrokeBinding binding;
    binding.stroke_unit[0][7] = 2;
    binding.stroke_unit[1][7] = 0;
    CHECK(binding.unit_for(KeySide::First, 7) == 2);
    CHECK(binding.unit_for(KeySide::Second, 7) == 0);
    CHECK(binding.unit_for(KeySide::First, 8) == kAnyUnit);
    const IdentityWarp identity;
    IntervalWarp registration;
    static_cast<StrokeBinding&>(registration) = binding;
    registration.warp = &identity;
    CHECK(registration.unit_for(KeySide::First, 7) == 2);
    CHECK_FALSE(registration.allow_outside);
    CHECK_FALSE(registration.require_unit);
}
