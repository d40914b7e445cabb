#include <catch2/catch.hpp>

#include "synth/key_embedding.h"
#include "synth/two_part_interval.h"
#include "warp/warp.h"

using namespace ib;

TEST_CASE("key strokes embed in their unit and warp to any t", "[synth][embedding]") {
    const test::TwoPartInterval in;
    const IntervalWarp reg = in.registration();
    const std::vector<Embedding> e = embed_key_strokes(reg, KeySide::Second, in.strokes[1], "key2");
    REQUIRE(e.size() == 2);
    CHECK(e[0].unit == 0);
    CHECK(e[1].unit == 1);
    CHECK(e[1].side == KeySide::Second);
    std::vector<std::vector<Vec2>> out;
    warp_embedded(*in.warp.at(0.5), e, out);
    REQUIRE(out.size() == 2);
    CHECK(out[1][0] == in.strokes[1][1].points[0] + Vec2(0, 10));
    // The identity: every point stays put, in no unit.
    const IdentityWarp identity;
    IntervalWarp still;
    still.warp = &identity;
    const Embedding s = embed_key_stroke(still, KeySide::First, in.strokes[0][0], "key1");
    CHECK(s.unit == -1);
    std::vector<Vec2> at;
    identity.at(0.3)->apply(s, at);
    CHECK(at == in.strokes[0][0].points);
}
