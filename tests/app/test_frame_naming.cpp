#include <catch2/catch.hpp>

#include "app/frame_naming.h"

using namespace ib;

TEST_CASE("frames are NAME_NNNN.ext by default, wider when the last frame needs it", "[app][naming]") {
    const FrameNaming n = FrameNaming::prefixed("walk");
    CHECK(n.file_name(7, 30, "svg") == "walk_0007.svg");
    CHECK(n.file_name(7, 123456, "png") == "walk_000007.png");
    CHECK(n.frame_of("walk_0007.svg") == 7L);
    CHECK(n.frame_of("walk_12.json") == 12L);
    CHECK_FALSE(n.frame_of("walk_0007.gif"));
    CHECK_FALSE(n.frame_of("walk_.svg"));
    CHECK_FALSE(n.frame_of("walk_00a7.svg"));
    CHECK_FALSE(n.frame_of("run_0007.svg"));
    CHECK(n.shot_name() == "walk");
}

TEST_CASE("a pattern's '#', '@' and %0Nd give the digits, its extension the format", "[app][naming]") {
    struct Case {
        const char* pattern;
        const char* frame_1001;
        const char* extension;
    };
    for (const Case& c : {Case{"frame.####.png", "frame.1001.svg", "png"}, Case{"frame.######.exr", "", ""},
                          Case{"shot_@@@@@.svg", "shot_01001.svg", "svg"}, Case{"f%04d.json", "f1001.svg", "json"},
                          Case{"f%d", "f1001.svg", ""}, Case{"f.%06d_v2.png", "f.001001_v2.svg", "png"},
                          Case{"##", "1001.svg", ""}}) {
        INFO(c.pattern);
        const Parsed<FrameNaming> n = parse_frame_pattern(c.pattern);
        if (!*c.frame_1001) {
            CHECK_FALSE(n.ok());
            continue;
        }
        REQUIRE(n.ok());
        CHECK(n->extension == c.extension);
        CHECK(n->file_name(1001, 2000, "svg") == c.frame_1001);
        CHECK(n->frame_of(c.frame_1001) == 1001L);
    }
    const FrameNaming hashes = *parse_frame_pattern("frame.####.png");
    CHECK(hashes.file_name(12, 20, "png") == "frame.0012.png");
    CHECK(hashes.file_name(123456, 200000, "png") == "frame.123456.png");  // wider, as printf
    CHECK(hashes.shot_name() == "frame");
    CHECK(parse_frame_pattern("####.png")->shot_name() == "frame");
    CHECK_FALSE(hashes.frame_of("frame.0012.gif"));
    CHECK_FALSE(hashes.frame_of("frame_0012.png"));
}

TEST_CASE("a file name with two frame numbers, or none, is not a pattern", "[app][naming]") {
    CHECK(has_frame_pattern("a.#.png"));
    CHECK(has_frame_pattern("a%03d"));
    CHECK_FALSE(has_frame_pattern("out"));
    CHECK_FALSE(has_frame_pattern("100%"));
    CHECK_FALSE(has_frame_pattern("a%6d"));  // printf pads it with spaces: not a frame number
    for (const char* bad : {"a.##.@@.png", "a%d%d", "a#b#", "plain.png"}) {
        INFO(bad);
        CHECK_FALSE(parse_frame_pattern(bad).ok());
    }
}
