#include <catch2/catch.hpp>

#include "app/auto_register.h"
#include "app/limits.h"
#include "app/scene.h"
#include "core/error.h"

using namespace ib;

namespace {
Scene scene_with_frames(long first, long last) {
    Scene s;
    s.width = s.height = 100;
    s.first_frame = first;
    s.last_frame = last;
    return s;
}
Stroke line(Vec2 a, Vec2 b) {
    Stroke s;
    s.points = {a, b};
    return s;
}
// A run of the whole scene under limits `l`.
RunRequest run_with(const ResourceLimits& l) {
    RunRequest request;
    request.limits = l;
    return request;
}
ErrorKind kind_of(const Scene& s, const ResourceLimits& l) {
    try {
        check_limits(s, run_with(l));
    } catch (const Error& e) {
        return e.kind();
    }
    return ErrorKind::Internal;  // "no error"
}
}  // namespace

TEST_CASE("limits: the frame count is the output range's", "[app][limits]") {
    ResourceLimits limits;
    Scene s = scene_with_frames(0, 20000);
    CHECK(kind_of(s, limits) == ErrorKind::Limit);
    RunRequest job = run_with(limits);
    job.frames = FrameSet(FrameRange{5000, 5100});  // a farm job of a long scene
    CHECK_NOTHROW(check_limits(s, job));
}

TEST_CASE("limits: density grid cells, raised by --limit or a larger cell", "[app][limits]") {
    ResourceLimits limits;
    Scene s = scene_with_frames(0, 10);
    s.width = s.height = 100000;  // 8 px grid cells: 12,536 x 12,536 cells
    try {
        check_limits(s, run_with(limits));
        FAIL("no limit error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Limit);
        CHECK_THAT(e.what(), Catch::Contains("--limit grid-cells=N") && Catch::Contains("--cell"));
    }
    s.params.density.lattice_cell = 128;
    CHECK_NOTHROW(check_limits(s, run_with(limits)));
    s.params.density.lattice_cell = 32;
    set_limit(limits, "grid-cells=200000000");
    CHECK_NOTHROW(check_limits(s, run_with(limits)));
}

TEST_CASE("limits: set_limit takes NAME=positive integer", "[app][limits]") {
    ResourceLimits limits;
    set_limit(limits, "lattice-quads=7");
    CHECK(limits.lattice_quads == 7);
    CHECK_THROWS_AS(set_limit(limits, "lattice-quads=0"), Error);
    CHECK_THROWS_AS(set_limit(limits, "lattice-quads=1e3"), Error);
    CHECK_THROWS_AS(set_limit(limits, "no-such-limit=3"), Error);
}

TEST_CASE("limits: a registration lattice over lattice-quads is refused before the fit", "[app][limits]") {
    LayerTrack track;
    track.name = "body";
    track.keys.resize(2);
    track.keys[0].source = "k1.json";
    for (int i = 0; i < 20; ++i) {
        track.keys[0].strokes.push_back(line({0, 40.0 * i}, {800, 40.0 * i}));
        track.keys[1].strokes.push_back(line({30, 40.0 * i + 25}, {830, 40.0 * i + 25}));
    }
    const size_t quads = registration_quads(track.keys[0].strokes, [] {
        RegistrationParams p;
        p.cell = 16;
        return p;
    }());
    REQUIRE(quads > 100);
    try {
        register_layer_interval(track, 0, 32, long(quads) - 1);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Limit);
        CHECK_THAT(e.what(), Catch::Contains("k1.json") && Catch::Contains("layer \"body\", keys 0 and 1") &&
                                 Catch::Contains("(" + std::to_string(quads) + ")") &&
                                 Catch::Contains("--limit lattice-quads=N"));
    }
    CHECK(register_layer_interval(track, 0, 32, long(quads)).lattice.quads.size() == quads);
}

TEST_CASE("limits: check_key_limits counts one key's strokes and points", "[app][limits]") {
    ResourceLimits l;
    l.points_per_stroke = 10;
    const std::vector<Stroke> one = {line({0, 0}, {32, 0})};  // 2 points + 8 subdivisions of 4 px
    CHECK_NOTHROW(check_key_limits(one, "k.json", "", 4, 0, l));
    l.points_per_stroke = 9;
    CHECK_THROWS_AS(check_key_limits(one, "k.json", "", 4, 0, l), Error);
    l.points_per_stroke = 100;
    l.strokes_per_key = 1;
    CHECK_THROWS_AS(check_key_limits({one[0], one[0]}, "k.json", "", 4, 0, l), Error);
}
