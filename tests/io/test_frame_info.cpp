#include <catch2/catch.hpp>

#include "io/frame_info.h"

using namespace ib;

TEST_CASE("a frame's layer info beyond its layers reads as an inbetween at t = 0", "[io][frame]") {
    FrameInfo info;
    info.frame = 3000000000L;  // frame numbers are long
    info.layers = {{0.25, false}, {1.0, true}};
    CHECK(info.layer(1).is_key);
    CHECK(info.layer(0).t == 0.25);
    CHECK_FALSE(info.layer(7).is_key);
    CHECK(info.layer(7).t == 0.0);
    CHECK(info.frame > 2147483647L);
}
