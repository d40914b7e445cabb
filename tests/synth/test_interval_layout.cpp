#include <catch2/catch.hpp>

#include "synth/interval_layout.h"
#include "synth/two_part_interval.h"

using namespace ib;

TEST_CASE("an interval's layout numbers candidates across keys and groups them by warp unit", "[synth][layout]") {
    const test::TwoPartInterval in(3);
    const IntervalLayout layout(in.key(0), in.key(1), in.registration());
    REQUIRE(layout.candidate_count() == 12);
    // Key 1's candidates first, then key 2's.
    CHECK(layout.side_of(5) == 0);
    CHECK(layout.side_of(6) == 1);
    CHECK(layout.ref(7) == CandidateRef{KeySide::Second, 1, 0});
    CHECK(layout.candidate(7).index == 1);
    CHECK(layout.key_stroke_of(9).id == 11);
    // Two parts in unit order, each with one stroke per key and its candidates.
    REQUIRE(layout.parts().size() == 2);
    for (int unit = 0; unit < 2; ++unit) {
        const Part& part = layout.parts()[size_t(unit)];
        CHECK(part.unit == unit);
        CHECK(part.strokes[0] == std::vector<size_t>{size_t(unit)});
        CHECK(part.strokes[1] == std::vector<size_t>{size_t(unit)});
        CHECK(part.candidates.size() == 6);
        for (size_t g : part.candidates) CHECK(layout.embedding_of(g).unit == unit);
    }
    // Siblings: the candidates of one key stroke; slots: one per key stroke.
    CHECK(layout.siblings(4) == std::vector<size_t>{3, 4, 5});
    CHECK(layout.key_stroke_slots() == 4);
    CHECK(layout.key_stroke_slot_of_candidates() == std::vector<size_t>{0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3});
    CHECK(layout.key_stroke_slot(0) == 0);
    CHECK(layout.key_stroke_slot(4) == 1);
    CHECK(layout.key_stroke_slot(6) == 2);
    CHECK(layout.key_stroke_slot(11) == 3);
}

TEST_CASE("a layout's strokes outside their required unit are an input error naming the key", "[synth][layout]") {
    test::TwoPartInterval in;
    IntervalWarp registration = in.registration();
    registration.require_unit = true;
    // A warp whose embeddings all lie outside: the binding forbids it.
    const test::StillUnitWarp outside(0);
    registration.warp = &outside;
    const std::string error = test::input_error_of([&] { IntervalLayout(in.key(0), in.key(1), registration); });
    CHECK(error.find("key1") != std::string::npos);
    CHECK(error.find("outside every quad") != std::string::npos);
    registration.allow_outside = true;
    CHECK(test::input_error_of([&] { IntervalLayout(in.key(0), in.key(1), registration); }) == "no error");
}
