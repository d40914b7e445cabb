#include <catch2/catch.hpp>

#include "app/frame_range.h"

using namespace ib;

TEST_CASE("an oiiotool frame list reads ranges, steps and single frames", "[app][range]") {
    const Parsed<FrameSet> set = parse_frame_list("1001-1010,1020-1030x2,1040");
    REQUIRE(set.ok());
    CHECK(set->count() == 10 + 6 + 1);
    CHECK(set->contains(1001));
    CHECK(set->contains(1010));
    CHECK_FALSE(set->contains(1011));
    CHECK(set->contains(1022));
    CHECK_FALSE(set->contains(1021));
    CHECK(set->contains(1040));
    CHECK(set->first() == 1001);
    CHECK(set->last() == 1040);
    CHECK(set->next_at_or_after(1011) == 1020);
    CHECK(set->next_at_or_after(1021) == 1022);
    CHECK_FALSE(set->next_at_or_after(1041));
    CHECK(set->overlaps(1031, 1040));
    CHECK_FALSE(set->overlaps(1031, 1039));
    CHECK_FALSE(set->overlaps(1023, 1023));
}

TEST_CASE("a step's last frame is the last one on it, and A- runs to the end", "[app][range]") {
    const Parsed<FrameSet> stepped = parse_frame_list("0-9x4");
    REQUIRE(stepped.ok());
    CHECK(stepped->spans().front() == FrameSpan{0, 8, 4});
    CHECK(stepped->count() == 3);
    const Parsed<FrameSet> open = parse_frame_list("5-");
    REQUIRE(open.ok());
    CHECK(open->contains(LONG_MAX));
    CHECK_FALSE(open->contains(4));
    // Within a scene's frames the set is finite.
    const FrameSet within = open->within({0, 20});
    CHECK(within.count() == 16);
    CHECK(parse_frame_list("3-30x5")->within({10, 20}).spans().front() == FrameSpan{13, 18, 5});
}

TEST_CASE("malformed or overlapping frame lists are refused, saying where", "[app][range]") {
    for (const char* bad : {"", ",", "1,", "a", "-3", "5-2", "1-4x0", "1-4x", "1x2", "1-4,3-8", "2,2", "1-2-3", " 1"}) {
        INFO(bad);
        CHECK_FALSE(parse_frame_list(bad).ok());
    }
    const Parsed<FrameSet> bad = parse_frame_list("1-4,7-x2");
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().offset == 4);
    CHECK(bad.error().message.find("7-x2") != std::string::npos);
}

TEST_CASE("the default set holds every frame, and a range's set its own", "[app][range]") {
    const FrameSet all;
    CHECK(all.contains(LONG_MIN));
    CHECK(all.next_at_or_after(LONG_MIN) == LONG_MIN);
    CHECK(all.next_at_or_after(7) == 7);
    CHECK(all.count() > 1e18);
    const FrameSet r(FrameRange{3, 7});
    CHECK(r.count() == 5);
    CHECK(FrameSet(FrameRange{3, 2}).empty());
    CHECK_FALSE(FrameSet::of_spans({{1, 5, 1}, {5, 9, 1}}));
}
