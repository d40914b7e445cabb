#include <catch2/catch.hpp>

#include "app/sequence.h"
#include "core/error.h"
#include "support.h"

using namespace ib;

namespace {

// Mean distance from the points of `a` to the nearest point of `b` moved by `offset`.
double mean_distance(const std::vector<Stroke>& a, const std::vector<Stroke>& b, Vec2 offset) {
    double sum = 0;
    size_t n = 0;
    for (const Stroke& s : a)
        for (const Vec2& p : s.points) {
            double best = 1e300;
            for (const Stroke& t : b)
                for (const Vec2& q : t.points) best = std::min(best, glm::distance(p, q + offset));
            sum += best;
            ++n;
        }
    return n ? sum / double(n) : 0;
}

// A track whose second key is its first moved by `offset`, with a lattice saying so.
LayerTrack moving_track(const std::string& name, const std::vector<Stroke>& strokes, Vec2 offset, long frames) {
    LayerTrack t;
    t.name = name;
    LayerKey a, b;
    a.frame = 0;
    a.key_index = 0;
    a.source = name + "-key1";
    a.strokes = strokes;
    b = a;
    b.frame = frames;
    b.key_index = 1;
    b.source = name + "-key2";
    for (Stroke& s : b.strokes)
        for (Vec2& p : s.points) p += offset;
    std::vector<Vec2> pts;
    for (const Stroke& s : strokes) pts.insert(pts.end(), s.points.begin(), s.points.end());
    LatticeUnit unit;
    unit.lattice = covering_lattice(pts, 32, 2);
    for (Vec2& v : unit.lattice.second) v += offset;
    IntervalSpec iv;
    iv.lattice = std::make_shared<LatticeWarp>(std::vector<LatticeUnit>{unit});
    t.keys = {a, b};
    t.intervals = {iv};
    return t;
}

}  // namespace

TEST_CASE("layers move independently, each with its own lattice", "[app][layers]") {
    Warnings w;
    const Drawing d = read_drawing_file(test::source_path("samples/01_style/key1.json"), w);
    const std::vector<Stroke>& strokes = d.layers[0].strokes;
    Scene scene;
    scene.width = d.width;
    scene.height = d.height;
    scene.first_frame = 0;
    scene.last_frame = 10;
    scene.layers.push_back(moving_track("right", strokes, {80, 0}, 10));
    scene.layers.push_back(moving_track("up", strokes, {0, -60}, 10));
    RunRequest o;
    o.threads = 2;
    const SequenceResult r = run_sequence(scene, o);
    REQUIRE(r.frames.size() == 11);
    for (long f : {3L, 5L, 8L}) {
        const OutputFrame& fr = r.frames[size_t(f)];
        const double t = double(f) / 10;
        REQUIRE(fr.layers[0].state == LayerState::Inbetween);
        const auto& right = fr.drawing.layers[0].strokes;
        const auto& up = fr.drawing.layers[1].strokes;
        INFO("frame " << f);
        // Each layer's strokes lie along the key drawing moved by its own
        // lattice at t, not along the other layer's.
        const double right_own = mean_distance(right, strokes, t * Vec2(80, 0));
        const double right_other = mean_distance(right, strokes, t * Vec2(0, -60));
        const double up_own = mean_distance(up, strokes, t * Vec2(0, -60));
        const double up_other = mean_distance(up, strokes, t * Vec2(80, 0));
        CHECK(right_own < 4.0);
        CHECK(up_own < 4.0);
        CHECK(right_other > 3 * right_own);
        CHECK(up_other > 3 * up_own);
        // The reference flow of every point is the lattice's motion per frame.
        for (const auto& v : fr.layers[0].synthesis.flow)
            for (const Vec2& x : v) CHECK(glm::distance(x, Vec2(8, 0)) < 1e-6);
    }
}

TEST_CASE("a key stroke outside its lattice is an error unless extended", "[app][layers]") {
    Warnings w;
    const Drawing d = read_drawing_file(test::source_path("samples/01_style/key1.json"), w);
    Scene scene;
    scene.width = d.width;
    scene.height = d.height;
    scene.last_frame = 4;
    LayerTrack t = moving_track("l", d.layers[0].strokes, {10, 0}, 4);
    // A lattice over the left half only.
    LatticeUnit unit;
    unit.lattice = covering_lattice({{250, 300}, {300, 250}, {300, 350}}, 64, 1);
    t.intervals[0].lattice = std::make_shared<LatticeWarp>(std::vector<LatticeUnit>{unit});
    t.intervals[0].stroke_unit[0].clear();
    for (const Stroke& s : t.keys[0].strokes) t.intervals[0].stroke_unit[0][s.id] = 0;
    scene.layers.push_back(t);
    try {
        run_sequence(scene, RunRequest{});
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Input);
        CHECK_THAT(std::string(e.what()), Catch::StartsWith("l-key1: stroke ") &&
                                              Catch::Contains("lies outside every quad of its lattice"));
    }
    // Extended, the strokes outside follow their nearest quad: every frame is
    // made, each inbetween holds strokes, and the last is key 2 itself.
    scene.layers[0].intervals[0].allow_outside = true;
    const SequenceResult r = run_sequence(scene, RunRequest{});
    REQUIRE(r.frames.size() == 5);
    for (const OutputFrame& f : r.frames) CHECK_FALSE(f.drawing.layers[0].strokes.empty());
    const std::vector<Stroke>& last = r.frames.back().drawing.layers[0].strokes;
    REQUIRE(last.size() == t.keys[1].strokes.size());
    CHECK(last[0].points == t.keys[1].strokes[0].points);
}

TEST_CASE("keys' layers pair by name when every key names them alike, else by position with a warning",
          "[app][layers]") {
    auto drawing = [](const std::vector<std::pair<std::string, double>>& layers) {
        Drawing d;
        d.width = d.height = 200;
        for (const auto& [name, x] : layers) {
            Layer l;
            l.name = name;
            l.strokes.push_back(test::line_stroke(0, {x, 10}, {x, 90}, 9, 2.0));
            d.layers.push_back(l);
        }
        return d;
    };
    SceneSpec spec;
    spec.keys = {drawing({{"head", 10}, {"body", 100}}), drawing({{"body", 110}, {"head", 20}})};
    spec.key_paths = {"k1", "k2"};
    spec.key_frames = {0, 4};
    Warnings w;
    const Scene by_name = assemble_scene(spec, w);
    REQUIRE(by_name.layers.size() == 2);
    CHECK(by_name.layers[0].name == "head");
    CHECK(by_name.layers[0].keys[1].strokes.at(0).points[0].x == 20);  // key 2's head, not its body
    CHECK(by_name.layers[1].keys[1].strokes.at(0).points[0].x == 110);
    CHECK(w.list().empty());
    // Names that do not match: by position, and the user is told.
    spec.keys[1] = drawing({{"torso", 110}, {"face", 20}});
    Warnings w2;
    const Scene by_position = assemble_scene(spec, w2);
    CHECK(by_position.layers[0].keys[1].strokes.at(0).points[0].x == 110);
    REQUIRE(w2.list().size() == 2);
    CHECK(w2.list()[0].find("k2: layer 0 is \"torso\" here and \"head\" in the first key") != std::string::npos);
}
