#include <catch2/catch.hpp>

#include "app/auto_register.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/scene.h"
#include "app/scene_file.h"
#include "app/scene_writer.h"
#include "warp/lattice_warp.h"
#include "core/error.h"
#include "support.h"

using namespace ib;
namespace fs = std::filesystem;

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
    static const fs::path dir = test::temp_folder("scene");
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
}
std::string key_path(int k) { return test::source_path("samples/01_style/key" + std::to_string(k) + ".json"); }
std::string error_of(const std::string& path) {
    Warnings w;
    try {
        load_scene_file(path, w);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("a scene file gives keys, frames, strategy, parameters and outputs", "[app][scene]") {
    const std::string path = write_temp("s.json", R"({
      "format": "inbetween-scene", "version": 1,
      "keys": [{"drawing": ")" + key_path(1) + R"(", "frame": 0}, {"drawing": ")" + key_path(2) + R"(", "frame": 13}],
      "seed": 9, "strategy": "2,4,0.02,sync", "timing": "ease-in",
      "parameters": {"lattice_cell": 16, "candidates_per_stroke": 5},
      "output": {"directory": "frames", "formats": ["svg", "json"], "name": "shot"}})");
    Warnings w;
    const Scene s = load_scene_file(path, w);
    REQUIRE(s.layers.size() == 1);
    REQUIRE(s.layers[0].keys.size() == 2);
    CHECK(s.layers[0].keys[1].frame == 13);
    CHECK(s.first_frame == 0);
    CHECK(s.last_frame == 13);
    CHECK(s.layers[0].intervals[0].spacing(0.5) == Approx(0.25));
    CHECK(s.seed == 9);
    CHECK(s.params.strategy == Strategy{2, 4, 0.02, true});
    CHECK(s.params.density.lattice_cell == 16);
    CHECK(s.params.candidates.per_stroke == 5);
    CHECK(s.output.json);
    CHECK(s.output.name == "shot");
    CHECK(fs::path(s.output.directory) == fs::path(path).parent_path() / "frames");
    CHECK(is_scene_file(path));
    CHECK_FALSE(is_scene_file(key_path(1)));
}

TEST_CASE("a scene's output folder must stay inside the scene's folder", "[app][scene]") {
    for (const char* d : {"../up", "/abs/olute", "a/../../b"}) {
        const std::string path = write_temp("dir.json", R"({
          "format": "inbetween-scene", "version": 1,
          "keys": [{"drawing": ")" + key_path(1) + R"(", "frame": 0}, {"drawing": ")" + key_path(2) + R"(", "frame": 3}],
          "output": {"directory": ")" + d + R"("}})");
        Warnings w;
        const Scene s = load_scene_file(path, w);  // refused when the run has no -o of its own
        INFO(d);
        REQUIRE(s.output.directory_refused);
        CHECK_THAT(s.output.directory_refused->what(), Catch::Contains("/output/directory"));
    }
    const std::string inside = write_temp("dir.json", R"({
      "format": "inbetween-scene", "version": 1,
      "keys": [{"drawing": ")" + key_path(1) + R"(", "frame": 0}, {"drawing": ")" + key_path(2) + R"(", "frame": 3}],
      "output": {"directory": "a/../frames/./x"}})");
    Warnings w;
    const Scene s = load_scene_file(inside, w);
    CHECK_FALSE(s.output.directory_refused);
    CHECK(fs::path(s.output.directory) == fs::path(inside).parent_path() / "frames/x");
}

TEST_CASE("inbetween counts per interval", "[app][scene]") {
    const std::string path = write_temp("n.json", R"({"format": "inbetween-scene", "version": 1,
      "keys": [{"drawing": ")" + key_path(1) + R"("}, {"drawing": ")" + key_path(2) + R"("}, {"drawing": ")" +
                                                  key_path(1) + R"("}],
      "inbetweens": [3, 5]})");
    Warnings w;
    const Scene s = load_scene_file(path, w);
    CHECK(s.layers[0].keys[1].frame == 4);
    CHECK(s.layers[0].keys[2].frame == 10);
}

TEST_CASE("scene errors name the file and the pointer", "[app][scene]") {
    const std::string p1 = write_temp("e1.json", R"({"format": "inbetween-scene", "version": 1, "keys": [{"drawing": "a.json"}]})");
    CHECK(error_of(p1) == p1 + ":/keys: a scene needs at least 2 keys");
    const std::string p2 = write_temp("e2.json", R"({"format": "inbetween-scene", "version": 1, "inbetweens": 3,
      "keys": [{"drawing": ")" + key_path(1) + R"("}, {"drawing": ")" + key_path(2) + R"("}], "strategy": {"delta_x": 1}})");
    CHECK(error_of(p2) == p2 + ":/strategy/delta_x: unknown key \"delta_x\"");
    const std::string p3 = write_temp("e3.json", R"({"format": "inbetween-scene", "version": 1, "inbetweens": 3,
      "keys": [{"drawing": "nope.json"}, {"drawing": ")" + key_path(2) + R"("}]})");
    CHECK_THAT(error_of(p3), Catch::Contains("nope.json: cannot open"));
    const std::string p4 = write_temp("e4.json", R"({"format": "inbetween-scene", "version": 1,
      "keys": [{"drawing": "a", "frame": 1}, {"drawing": "b"}]})");
    CHECK(error_of(p4) == p4 + ":/keys: either every key has a \"frame\" or none has");
    const std::string p5 = write_temp("e5.json", R"({"format": "inbetween-scene", "version": 1, "inbetweens": 3,
      "keys": [{"drawing": ")" + key_path(1) + R"("}, {"drawing": ")" + key_path(2) + R"("}], "timing": "bouncy"})");
    CHECK_THAT(error_of(p5), Catch::StartsWith(p5 + ":/timing: unknown timing \"bouncy\""));
}

TEST_CASE("key frames must increase", "[app][scene]") {
    SceneSpec s;
    Warnings w;
    s.keys = {read_drawing_file(key_path(1), w), read_drawing_file(key_path(2), w)};
    s.key_paths = {key_path(1), key_path(2)};
    s.key_frames = {5, 5};
    CHECK_THROWS_AS(assemble_scene(s, w), Error);
    s.key_frames = {0, 1};  // no inbetween at all is fine
    CHECK_NOTHROW(assemble_scene(s, w));
}

// Two keys, frames 0 and 5: key 1 of the test drawings, and `second` (key 1
// moved by `shift` when not given).
static SceneSpec two_keys(Vec2 shift, const Drawing* second = nullptr) {
    SceneSpec s;
    Warnings w;
    const Drawing a = read_drawing_file(key_path(1), w);
    Drawing b = second ? *second : a;
    for (Stroke& st : b.layers[0].strokes)
        for (Vec2& p : st.points) p += shift;
    s.keys = {a, b};
    s.key_paths = {"a", "b"};
    s.key_frames = {0, 5};
    return s;
}

TEST_CASE("keys that do not line up are registered, or warned about with --register none", "[app][scene]") {
    SceneSpec s = two_keys(Vec2(150, 0));
    Warnings w;
    const Drawing a = s.keys[0];
    Scene unregistered = assemble_scene(s, w);
    CHECK(w.list().empty());  // nothing is said before registration has run
    register_intervals(unregistered, RegisterMode::None, w);
    REQUIRE(w.list().size() == 1);
    CHECK_THAT(w.list()[0], Catch::Contains("no lattice"));
    CHECK_FALSE(unregistered.layers[0].intervals[0].lattice);

    Warnings fitted;
    Scene registered = assemble_scene(s, fitted);
    register_intervals(registered, RegisterMode::Auto, fitted);
    CHECK(fitted.list().empty());
    const IntervalSpec& iv = registered.layers[0].intervals[0];
    REQUIRE(iv.registration);
    CHECK(iv.registration->used);
    REQUIRE(iv.lattice);
    CHECK(iv.registration->fit.mean < 1.0);       // the same strokes, moved: a near-exact fit
    CHECK(iv.registration->in_place.mean > 50.0);

    // Keys already in place: checked, left as they are, no warning.
    Warnings quiet;
    s.keys = {a, a};
    Scene same = assemble_scene(s, quiet);
    register_intervals(same, RegisterMode::Auto, quiet);
    CHECK(quiet.list().empty());
    CHECK_FALSE(same.layers[0].intervals[0].lattice);
}

TEST_CASE("keys drawn alike are fitted once, whatever the thread count", "[app][scene]") {
    // Five keys alternating between a drawing and itself moved: intervals 0
    // and 2 (a -> b), 1 and 3 (b -> a) share their fits.
    SceneSpec s = two_keys(Vec2(150, 0));
    s.keys = {s.keys[0], s.keys[1], s.keys[0], s.keys[1], s.keys[0]};
    s.key_paths = {"a", "b", "a", "b", "a"};
    s.key_frames = {0, 5, 10, 15, 20};
    Warnings w;
    Scene one = assemble_scene(s, w), two = assemble_scene(s, w);
    RunRequest request;
    register_intervals(one, RegisterMode::Auto, w, request);
    request.threads = 2;
    register_intervals(two, RegisterMode::Auto, w, request);
    const auto& iv = one.layers[0].intervals;
    REQUIRE(iv[0].lattice);
    REQUIRE(iv[1].lattice);
    CHECK(iv[0].lattice == iv[2].lattice);  // one warp, shared
    CHECK(iv[1].lattice == iv[3].lattice);
    CHECK(iv[0].lattice != iv[1].lattice);
    for (size_t i = 0; i < 4; ++i) {
        const Lattice& a = iv[i].lattice->unit(0).lattice;
        const Lattice& b = two.layers[0].intervals[i].lattice->unit(0).lattice;
        CHECK(a.second == b.second);  // the same fit on 2 threads
    }
}

TEST_CASE("a lattice that never moves registers nothing: its keys are fitted, a moving one wins", "[app][scene]") {
    // A Frite document of keys only: each group has a lattice, never
    // deformed onto the next key (hand/keys.xml).
    const SceneSpec s = two_keys(Vec2(150, 0));
    const Drawing& a = s.keys[0];
    Warnings w;
    std::vector<Vec2> ink;
    for (const Stroke& st : a.layers[0].strokes) ink.insert(ink.end(), st.points.begin(), st.points.end());
    const Lattice still = covering_lattice(ink, 32, 1);
    Lattice moving = still;
    for (Vec2& v : moving.second) v += Vec2(150, 0);
    for (const Lattice* given : {&still, static_cast<const Lattice*>(&moving)}) {
        Scene scene = assemble_scene(s, w);
        IntervalSpec& iv = scene.layers[0].intervals[0];
        iv.lattice = std::make_shared<LatticeWarp>(std::vector<LatticeUnit>{{*given, Spacing::linear(), {}}});
        for (const Stroke& st : a.layers[0].strokes) iv.stroke_unit[0][st.id] = 0;
        const auto before = iv.lattice;
        register_intervals(scene, RegisterMode::Auto, w);
        if (given == &moving) {
            CHECK(iv.lattice == before);  // a given registration always wins
            CHECK_FALSE(iv.registration);
            continue;
        }
        REQUIRE(iv.registration);
        CHECK(iv.registration->used);
        CHECK(iv.lattice != before);
        CHECK(iv.stroke_unit[0].empty());  // every stroke follows the fitted lattice
        CHECK(iv.registration->fit.mean < 1.0);
    }
    CHECK(w.list().empty());
}

TEST_CASE("a key that only adds ink where the other key is still is not fitted", "[app][scene]") {
    // Roots that grow: key 1's ink lies on key 2's, key 2 draws more beside
    // it. Both ways the keys are far apart on average, one way they are in
    // place; a fit would drag key 1 onto the new ink.
    Warnings w;
    Drawing grown = read_drawing_file(key_path(1), w);
    for (int k = 0; k < 6; ++k)
        grown.layers[0].strokes.push_back(test::line_stroke(900 + k, Vec2(20, 20 + 12 * k), Vec2(700, 60 + 12 * k), 60));
    const SceneSpec s = two_keys(Vec2(0, 0), &grown);
    Scene scene = assemble_scene(s, w);
    register_intervals(scene, RegisterMode::Auto, w);
    const IntervalSpec& iv = scene.layers[0].intervals[0];
    REQUIRE(iv.registration);
    CHECK(iv.registration->in_place.mean > 4.0);
    CHECK(iv.registration->in_place.forward < 0.5);
    CHECK_FALSE(iv.registration->used);
    CHECK_FALSE(iv.lattice);
    CHECK(w.list().empty());
}

TEST_CASE("convert writes valid JSON whatever the layer names hold", "[app][scene]") {
    Scene scene;
    scene.width = scene.height = 100;
    scene.last_frame = 2;
    LayerTrack t;
    t.name = "arm\tleft \"front\" \\ \x01";
    for (long f : {0L, 2L}) {
        LayerKey k;
        k.frame = f;
        k.strokes.push_back(test::line_stroke(0, {10, 10}, {90, 90}, 5));
        t.keys.push_back(k);
    }
    t.intervals.resize(1);
    scene.layers.push_back(t);
    const auto files = scene_files(scene, "out");
    REQUIRE(!files.empty());
    const nlohmann::json j = nlohmann::json::parse(files[0].second);  // throws on invalid JSON
    CHECK(j["layers"][0]["name"] == t.name);
}

TEST_CASE("a farm job's keys are read in full, the scene's others as outlines", "[app][scene]") {
    std::string keys;
    for (int k = 0; k < 4; ++k)
        keys += std::string(k ? ", " : "") + "{\"drawing\": \"" + key_path(k % 2 + 1) + "\", \"frame\": " +
                std::to_string(3 * k) + "}";
    const std::string path =
        write_temp("job.json", "{\"format\": \"inbetween-scene\", \"version\": 1, \"keys\": [" + keys + "]}");
    Warnings w;
    const Scene all = load_scene_file(path, w);
    const Scene job = load_scene_file(path, w, KeyReading{read_drawing_file, std::make_pair(size_t(1), size_t(2))});
    REQUIRE(job.layers.size() == all.layers.size());
    for (size_t l = 0; l < all.layers.size(); ++l) {
        CHECK(job.layers[l].name == all.layers[l].name);
        for (size_t k = 0; k < 4; ++k) {
            INFO("layer " << l << " key " << k);
            CHECK(job.layers[l].keys[k].frame == all.layers[l].keys[k].frame);
            const auto& got = job.layers[l].keys[k].strokes;
            const auto& want = all.layers[l].keys[k].strokes;
            if (k == 1 || k == 2) {
                REQUIRE(got.size() == want.size());
                for (size_t s = 0; s < got.size(); ++s) CHECK(got[s].points == want[s].points);
            } else {
                CHECK(got.empty());
            }
        }
    }
    CHECK(job.width == all.width);
}
