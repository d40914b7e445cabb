// Runs on the real Frite documents in ../shared/data/frite (skipped when absent).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "app/frite_scene.h"
#include "app/scene_file.h"
#include "app/outputs.h"
#include "app/scene_writer.h"
#include "app/sequence.h"
#include "density/grid.h"
#include "geom/ink.h"
#include "geom/visibility.h"
#include "warp/motion_path.h"
#include "io/atomic_file.h"
#include "app/auto_register.h"
#include "warp/registration.h"
#include "render_outputs.h"
#include "support.h"

using namespace ib;
namespace fs = std::filesystem;

namespace {

// Nearest-point distances from `from` to the point set `to` (bucket grid).
std::vector<double> nearest_distances(const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
    const double cell = 16;
    std::map<std::pair<long, long>, std::vector<Vec2>> grid;
    for (const Vec2& p : to) grid[{long(std::floor(p.x / cell)), long(std::floor(p.y / cell))}].push_back(p);
    std::vector<double> d;
    for (const Vec2& p : from) {
        double best = 1e300;
        const long cx = long(std::floor(p.x / cell)), cy = long(std::floor(p.y / cell));
        for (long r = 0; r < 400; ++r) {
            for (long y = cy - r; y <= cy + r; ++y)
                for (long x = cx - r; x <= cx + r; ++x) {
                    if (std::max(std::labs(x - cx), std::labs(y - cy)) != r) continue;
                    auto it = grid.find({x, y});
                    if (it == grid.end()) continue;
                    for (const Vec2& q : it->second) best = std::min(best, glm::distance(p, q));
                }
            if (best <= r * cell) break;
        }
        d.push_back(best);
    }
    return d;
}

struct WarpDistance {
    double mean = 0, p95 = 0;
    size_t points = 0;
};

WarpDistance summarize(std::vector<double> d) {
    WarpDistance w;
    if (d.empty()) return w;
    w.points = d.size();
    for (double x : d) w.mean += x;
    w.mean /= double(d.size());
    std::sort(d.begin(), d.end());
    w.p95 = d[std::min(d.size() - 1, size_t(0.95 * double(d.size())))];
    return w;
}

// Key-1 strokes of every registered interval carried to t = 1 by `warp_of`,
// against the key-2 strokes.
WarpDistance warp_distance(const Scene& scene, bool swap_configurations, bool identity) {
    std::vector<double> all;
    for (const LayerTrack& t : scene.layers)
        for (size_t i = 0; i < t.intervals.size(); ++i) {
            const IntervalSpec& iv = t.intervals[i];
            if (!iv.lattice || iv.hold || t.keys[i + 1].strokes.empty()) continue;
            std::vector<LatticeUnit> units;
            for (size_t u = 0; u < iv.lattice->unit_count(); ++u) {
                LatticeUnit unit = iv.lattice->unit(u);
                if (swap_configurations) std::swap(unit.lattice.first, unit.lattice.second);
                units.push_back(unit);
            }
            const LatticeWarp warp(units);
            const auto frame = warp.at(1.0);
            std::vector<Vec2> from, to;
            for (const Stroke& s : t.keys[i].strokes) {
                auto it = iv.stroke_unit[0].find(s.id);
                if (it == iv.stroke_unit[0].end() || it->second < 0) continue;  // not registered
                std::vector<Vec2> out = s.points;
                if (!identity) frame->apply(warp.embed(KeySide::First, s.points, it->second), out);
                from.insert(from.end(), out.begin(), out.end());
            }
            for (const Stroke& s : t.keys[i + 1].strokes) to.insert(to.end(), s.points.begin(), s.points.end());
            const auto d = nearest_distances(from, to);
            all.insert(all.end(), d.begin(), d.end());
        }
    return summarize(all);
}

// One interval's key-1 strokes that Frite registered (in a group), as
// stored, and the key-2 points.
struct IntervalInk {
    std::vector<Stroke> registered;
    std::vector<Vec2> second;
};

IntervalInk interval_ink(const LayerTrack& t, size_t i) {
    IntervalInk ink;
    for (const Stroke& s : t.keys[i].strokes) {
        auto it = t.intervals[i].stroke_unit[0].find(s.id);
        if (it != t.intervals[i].stroke_unit[0].end() && it->second >= 0) ink.registered.push_back(s);
    }
    for (const Stroke& s : t.keys[i + 1].strokes) ink.second.insert(ink.second.end(), s.points.begin(), s.points.end());
    return ink;
}

// Mean distance from key-1 strokes carried to t = 1 to the key-2 points.
double stored_residual(const LayerTrack& t, size_t i, const IntervalInk& ink) {
    const IntervalSpec& iv = t.intervals[i];
    const auto frame = iv.lattice->at(1.0);
    std::vector<Vec2> from;
    for (const Stroke& s : ink.registered) {
        std::vector<Vec2> out;
        frame->apply(iv.lattice->embed(KeySide::First, s.points, iv.stroke_unit[0].at(s.id)), out);
        from.insert(from.end(), out.begin(), out.end());
    }
    return summarize(nearest_distances(from, ink.second)).mean;
}

double fitted_residual(const IntervalInk& ink, const Registration& r) {
    const LatticeWarp warp({LatticeUnit{r.lattice, Spacing::linear(), {}}});
    const auto frame = warp.at(1.0);
    std::vector<Vec2> from;
    for (const Stroke& s : ink.registered) {
        std::vector<Vec2> out;
        frame->apply(warp.embed(KeySide::First, s.points, 0), out);
        from.insert(from.end(), out.begin(), out.end());
    }
    return summarize(nearest_distances(from, ink.second)).mean;
}

}  // namespace

TEST_CASE("Frite documents: key-1 strokes warped to t = 1 land on key-2 strokes", "[app][frite][shared]") {
    const auto files = test::frite_documents();
    if (files.empty()) {
        test::skip("../shared/data/frite is absent");
        return;
    }
    std::printf("%-45s %8s %8s %8s %8s %8s %8s\n", "document", "mean", "p95", "id mean", "id p95", "swap mean",
                "points");
    size_t registered = 0;
    for (const std::string& f : files) {
        Warnings w;
        const Scene scene = scene_from_frite(read_frite(f, w), f);
        const WarpDistance warped = warp_distance(scene, false, false);
        if (warped.points == 0) continue;  // nothing registered (keys only)
        const WarpDistance still = warp_distance(scene, false, true);
        const WarpDistance swapped = warp_distance(scene, true, false);
        std::printf("%-45s %8.2f %8.2f %8.2f %8.2f %8.2f %8zu\n",
                    fs::relative(f, fs::path(INBETWEEN_SHARED_DIR) / "data" / "frite").c_str(), warped.mean, warped.p95,
                    still.mean, still.p95, swapped.mean, warped.points);
        INFO(f << ": warped mean " << warped.mean << " p95 " << warped.p95 << ", unwarped mean " << still.mean
               << ", swapped mean " << swapped.mean);
        if (std::fabs(still.mean - warped.mean) < 1e-6 * (1 + still.mean)) {
            // Lattices that do not move (keys only, not registered): the warp
            // is the identity whichever way round.
            CHECK(swapped.mean == Approx(still.mean).margin(1e-6));
            continue;
        }
        // Registered strokes land within a few px of the next key's strokes...
        CHECK(warped.mean < 6.0);
        CHECK(warped.p95 < 20.0);
        // ... which neither standing still nor a swapped REF/TARGET achieves
        // where the lattices actually move.
        if (still.mean > 8.0) {
            CHECK(warped.mean < 0.5 * still.mean);
            CHECK(warped.mean < 0.5 * swapped.mean);
            ++registered;
        }
    }
    CHECK(registered >= 3);
}

TEST_CASE("Frite documents run end to end", "[app][frite][shared]") {
    const auto files = test::frite_documents();
    if (files.empty()) {
        test::skip("../shared/data/frite is absent");
        return;
    }
    for (const std::string& f : files) {
        INFO(f);
        Warnings w;
        Scene scene = scene_from_frite(read_frite(f, w), f);
        scene.params.candidates.per_stroke = 6;  // keep the suite fast
        RunRequest o;
        o.threads = 2;
        const SequenceResult r = run_sequence(scene, o);
        CHECK(r.frames.size() == size_t(scene.last_frame - scene.first_frame + 1));
        size_t strokes = 0;
        for (const OutputFrame& fr : r.frames)
            for (const Layer& l : fr.drawing.layers) strokes += l.strokes.size();
        CHECK(strokes > 0);
        // Every point of every frame is finite and near the canvas: within
        // one canvas size of it (the drawing may move partly off it).
        for (const OutputFrame& fr : r.frames)
            for (const Layer& l : fr.drawing.layers)
                for (const Stroke& s : l.strokes)
                    for (const Vec2& p : s.points) {
                        REQUIRE(std::isfinite(p.x));
                        REQUIRE(std::isfinite(p.y));
                        CHECK(p.x > -scene.width);
                        CHECK(p.x < 2 * scene.width);
                        CHECK(p.y > -scene.height);
                        CHECK(p.y < 2 * scene.height);
                    }
    }
}

TEST_CASE("a converted Frite document gives the same frames", "[app][frite][shared]") {
    const fs::path doc = fs::path(INBETWEEN_SHARED_DIR) / "data" / "frite" / "study" / "Lukas" / "animated.xml";
    std::error_code ec;
    if (!fs::is_regular_file(doc, ec)) {
        test::skip("../shared/data/frite is absent");
        return;
    }
    Warnings w;
    Scene direct = scene_from_frite(read_frite(doc.string(), w), doc.string());
    direct.params.candidates.per_stroke = 6;
    const fs::path folder = test::temp_folder("convert") / "scene";
    write_outputs(folder.string(), scene_files(direct, folder.string()));
    Scene converted = load_scene_file((folder / "scene.json").string(), w);
    converted.output = direct.output;
    RunRequest o;
    o.threads = 2;
    const auto a = test::render_outputs(direct, o, run_sequence(direct, o));
    const auto b = test::render_outputs(converted, o, run_sequence(converted, o));
    REQUIRE(a.size() == b.size());
    size_t same = 0;
    for (size_t i = 0; i < a.size(); ++i) same += a[i].second == b[i].second;
    CHECK(same == a.size());
    fs::remove_all(folder);
}

// The target: the fitted residual within 1.25x of Frite's stored,
// hand-made registration, per interval. Measured (docs/method.md,
// "Automatic registration", has the table): 15 of the 20 intervals whose keys
// are apart, and 1.13 px mean against 2.42 stored; not met where Frite's own
// residual is near 0 (Lukas, key 2 made by deforming key 1: 0.00 stored,
// 1.46 fitted) and on two walk, one cacarosa and one more Lukas interval
// (1.3-1.7x). What is asserted besides: where the keys are apart, the
// interval's residual as the run chooses it (the fit when it is 20% better
// than the keys in place) is never worse than in place, and over all
// intervals far below it.
TEST_CASE("Frite documents: registration from the strokes alone, against the stored one", "[app][frite][shared][registration]") {
    const auto files = test::frite_documents();
    if (files.empty()) {
        test::skip("../shared/data/frite is absent");
        return;
    }
    std::printf("%-45s %5s %5s %9s %9s %9s\n", "document", "layer", "intv", "in place", "stored", "fitted");
    size_t compared = 0, within = 0;
    double sum_in_place = 0, sum_chosen = 0, sum_stored = 0;
    for (const std::string& f : files) {
        Warnings w;
        const Scene scene = scene_from_frite(read_frite(f, w), f);
        for (size_t l = 0; l < scene.layers.size(); ++l) {
            const LayerTrack& t = scene.layers[l];
            for (size_t i = 0; i < t.intervals.size(); ++i) {
                if (!t.intervals[i].lattice || t.intervals[i].hold) continue;
                const IntervalInk ink = interval_ink(t, i);
                if (ink.registered.empty() || ink.second.empty()) continue;
                // Ignoring the stored lattices: the strokes alone.
                const Registration r = register_keys(ink.registered, t.keys[i + 1].strokes, RegistrationParams{});
                std::vector<Vec2> first;
                for (const Stroke& s : ink.registered) first.insert(first.end(), s.points.begin(), s.points.end());
                const double in_place = summarize(nearest_distances(first, ink.second)).mean;
                CHECK(second_key_folds(r.lattice).empty());  // 136 quads folded before stage 4 (issue 42)
                const double stored = stored_residual(t, i, ink), fitted = fitted_residual(ink, r);
                std::printf("%-45s %5zu %5zu %9.2f %9.2f %9.2f\n",
                            fs::relative(f, fs::path(INBETWEEN_SHARED_DIR) / "data" / "frite").c_str(), l, i, in_place,
                            stored, fitted);
                if (in_place <= kInPlaceCells * DensityParams{}.lattice_cell) continue;  // the run leaves these in place
                const bool used = r.fit.mean < kRegistrationGain * r.identity_fit.mean;
                const double chosen = used ? fitted : in_place;
                INFO(f << " layer " << l << " interval " << i << ": stored " << stored << " px, fitted " << fitted
                       << " px, in place " << in_place << " px");
                CHECK(chosen <= in_place * 1.05);
                within += fitted <= 1.25 * stored;
                sum_in_place += in_place;
                sum_chosen += chosen;
                sum_stored += stored;
                ++compared;
            }
        }
    }
    std::printf("intervals apart: %zu; mean residual in place %.2f, stored %.2f, as the run registers %.2f px; "
                "%zu within 1.25x of stored\n",
                compared, sum_in_place / double(compared), sum_stored / double(compared), sum_chosen / double(compared),
                within);
    CHECK(compared >= 10);
    CHECK(sum_chosen < 0.2 * sum_in_place);
    // Measured 0.47x and 15 of 20 before fits were made fold-free (stage 3,
    // docs/method.md "Automatic registration": folds 847 -> 136 on the
    // documents' key pairs, for a residual 16% higher); 0.61x and 11 of 20 since.
    CHECK(sum_chosen < 0.7 * sum_stored);
    CHECK(within * 20 >= compared * 10);
}

TEST_CASE("a Frite document of keys only is registered from its strokes, not cross-faded", "[app][frite][shared][registration]") {
    // hand/keys.xml: every group has a lattice that is never deformed onto
    // the next key, so the stored registration is the identity (an open hand
    // and a fist, 20 px apart); automatic registration fits one instead.
    const fs::path doc = fs::path(INBETWEEN_SHARED_DIR) / "data" / "frite" / "hand" / "keys.xml";
    std::error_code ec;
    if (!fs::is_regular_file(doc, ec)) {
        test::skip("../shared/data/frite is absent");
        return;
    }
    Warnings w;
    Scene scene = scene_from_frite(read_frite(doc.string(), w), doc.string());
    register_intervals(scene, RegisterMode::Auto, w);
    const IntervalSpec& iv = scene.layers[0].intervals[0];
    REQUIRE(iv.registration);
    CHECK(iv.registration->used);
    INFO("in place " << iv.registration->in_place.mean << " px, fitted " << iv.registration->fit.mean << " px");
    CHECK(iv.registration->fit.mean < 0.2 * iv.registration->in_place.mean);  // measured 2.4 vs 20.0
    // The moving registrations of the other documents are left as they are.
    const fs::path animated = fs::path(INBETWEEN_SHARED_DIR) / "data" / "frite" / "hand" / "animated.xml";
    Scene kept = scene_from_frite(read_frite(animated.string(), w), animated.string());
    const auto stored = kept.layers[0].intervals[0].lattice;
    register_intervals(kept, RegisterMode::Auto, w);
    CHECK(kept.layers[0].intervals[0].lattice == stored);
    CHECK_FALSE(kept.layers[0].intervals[0].registration);
}

namespace {

// The document under ../shared/data/frite, or "" when it is absent.
std::string frite_document(const std::string& relative) {
    const fs::path p = fs::path(INBETWEEN_SHARED_DIR) / "data" / "frite" / relative;
    std::error_code ec;
    return fs::is_regular_file(p, ec) ? p.string() : std::string();
}

// The shared document's scene, or false (the test marked skipped) when
// ../shared is absent.
bool shared_frite_scene(const std::string& relative, Scene& scene) {
    const std::string path = frite_document(relative);
    if (path.empty()) {
        test::skip("../shared/data/frite is absent");
        return false;
    }
    Warnings w;
    scene = scene_from_frite(read_frite(path, w), path);
    return true;
}

// A run on both threads, with the metrics when asked.
SequenceResult run_on_two_threads(const Scene& scene, bool metrics = false) {
    RunRequest o;
    o.threads = 2;
    o.metrics = metrics;
    return run_sequence(scene, o);
}

double frame_ink(const Layer& layer) {
    std::vector<const Stroke*> strokes;
    for (const Stroke& s : layer.strokes) strokes.push_back(&s);
    return rendered_ink(strokes);
}

// Whether some point of key stroke `id` of `strokes` is visible at t.
bool stroke_shows(const std::vector<Stroke>& strokes, int id, double t) {
    for (const Stroke& s : strokes)
        if (s.id == id)
            for (size_t i = 0; i < s.size(); ++i)
                if (s.visibility.empty() || visible_at(s.visibility[i], t)) return true;
    return false;
}

}  // namespace

TEST_CASE("growing-roots: the roots grow out of the stem", "[app][frite][shared][visibility]") {
    Scene scene;
    if (!shared_frite_scene("growing-roots/growing_roots.xml", scene)) return;
    const SequenceResult r = run_on_two_threads(scene);
    // Layer 1: key 2 (121 strokes with thresholds) held to frame 49.
    const LayerKey& key = scene.layers[0].keys[1];
    REQUIRE(key.frame == 2);
    std::vector<const Stroke*> full;
    for (const Stroke& s : key.strokes) full.push_back(&s);
    const double full_ink = rendered_ink(full);
    double previous = 0, last = 0;
    for (const OutputFrame& f : r.frames) {
        if (f.info.frame < 2 || f.info.frame > 49) continue;
        INFO("frame " << f.info.frame);
        const Layer& layer = f.drawing.layers[0];
        const double ink = frame_ink(layer);
        if (f.info.frame == 2) {
            // Only what is visible at t = 0: the stem's few strokes.
            size_t shown_points = 0, points = 0;
            for (const Stroke& s : key.strokes)
                for (size_t i = 0; i < s.size(); ++i) {
                    ++points;
                    shown_points += visible_at(s.visibility.empty() ? 0.0 : s.visibility[i], 0.0);
                }
            size_t drawn = 0;
            for (const Stroke& s : layer.strokes) drawn += s.size();
            CHECK(drawn <= shown_points);
            CHECK(double(shown_points) < 0.1 * double(points));
            CHECK(ink < 0.15 * full_ink);
        } else {
            CHECK(ink >= 0.95 * previous);  // rises, frame after frame
        }
        previous = ink;
        last = ink;
    }
    // The last frame (t = 47/48) shows the full roots.
    CHECK(last >= 0.95 * full_ink);
}

TEST_CASE("hand: strokes appear and disappear where the document says", "[app][frite][shared][visibility]") {
    Scene scene;
    if (!shared_frite_scene("hand/animated.xml", scene)) return;
    const std::vector<Stroke>& first = scene.layers[0].keys[0].strokes;
    const std::vector<Stroke>& second = scene.layers[0].keys[1].strokes;
    // Key 1's strokes that only appear, and that only disappear, during the interval.
    std::set<int> appearing, disappearing;
    for (const Stroke& s : first) {
        if (s.visibility.empty()) continue;
        if (std::all_of(s.visibility.begin(), s.visibility.end(), [](double v) { return v > 0; })) appearing.insert(s.id);
        if (std::all_of(s.visibility.begin(), s.visibility.end(), [](double v) { return v < 0 && v >= -1; }))
            disappearing.insert(s.id);
    }
    REQUIRE(appearing.size() > 10);
    REQUIRE(disappearing.size() > 10);
    const SequenceResult r = run_on_two_threads(scene);
    std::vector<size_t> shown_appearing, shown_disappearing;
    for (const OutputFrame& f : r.frames) {
        const LayerFrame& lf = f.layers[0];
        if (lf.state == LayerState::Key && f.info.frame == scene.layers[0].keys[0].frame) {
            // The key's frame: only what is visible at t = 0.
            for (const Stroke& s : f.drawing.layers[0].strokes) CHECK(appearing.count(s.id) == 0);
            continue;
        }
        if (lf.state != LayerState::Inbetween) continue;
        const double t = lf.synthesis.t;
        INFO("frame " << f.info.frame << " t " << t);
        size_t a = 0, d = 0;
        for (const Stroke& s : lf.synthesis.strokes) {
            if (s.from.key == 0) {
                // Drawn only from key strokes that show at t (forward)...
                CHECK(stroke_shows(first, s.from.key_stroke, t));
                a += appearing.count(s.from.key_stroke);
                d += disappearing.count(s.from.key_stroke);
            } else {
                // ... and from key 2's strokes as its frame shows them (backward).
                CHECK(stroke_shows(second, s.from.key_stroke, 0.0));
            }
        }
        shown_appearing.push_back(a);
        shown_disappearing.push_back(d);
    }
    REQUIRE(shown_appearing.size() == 3);
    // Appearing strokes come in, disappearing ones go, as the interval runs.
    CHECK(shown_appearing.front() < shown_appearing.back());
    CHECK(shown_disappearing.front() > shown_disappearing.back());
}

TEST_CASE("a synthetic Frite document: a stroke appears, another disappears", "[app][frite][visibility]") {
    Warnings w;
    const Scene scene = scene_from_frite(parse_frite(test::frite_visibility_document(), "doc.xml", w), "doc.xml");
    RunRequest o;
    const SequenceResult r = run_sequence(scene, o);
    REQUIRE(r.frames.size() == 11);
    // The first key's frame shows strokes 0 and 2 (stroke 1 has not appeared).
    std::set<int> at_key;
    for (const Stroke& s : r.frames[0].drawing.layers[0].strokes) at_key.insert(s.id);
    CHECK(at_key == std::set<int>{0, 2});
    // Ink drawn along each of the three lines (canvas y = 20, 50, 80).
    auto ink_along = [](const std::vector<Stroke>& strokes, double y) {
        double length = 0;
        for (const Stroke& s : strokes)
            for (size_t i = 0; i + 1 < s.size(); ++i)
                if (std::fabs(s.points[i].y - y) < 8 && std::fabs(s.points[i + 1].y - y) < 8)
                    length += glm::distance(s.points[i], s.points[i + 1]);
        return length;
    };
    for (const OutputFrame& f : r.frames) {
        const LayerFrame& lf = f.layers[0];
        if (lf.state != LayerState::Inbetween) continue;
        const double t = lf.synthesis.t;
        INFO("t " << t);
        const std::vector<Stroke>& drawn = lf.synthesis.strokes;
        CHECK(ink_along(drawn, 20) > 40);  // always there
        // The appearing line is absent before its threshold and there after
        // it (from both keys: key 2's copy appears with key 1's); the
        // disappearing one the other way round.
        if (t < 0.5) {
            CHECK(ink_along(drawn, 50) == 0);
        } else {
            CHECK(ink_along(drawn, 50) > 40);
            CHECK(ink_along(drawn, 80) == 0);
        }
        if (t < 0.35) CHECK(ink_along(drawn, 80) > 40);
    }
}

TEST_CASE("Frite trajectories: each lattice point stays on its path at every frame", "[app][frite][shared][paths]") {
    const std::vector<std::string> docs = {frite_document("richards-williams-front-walk/animated.xml"),
                                           frite_document("cacarosa/animated.xml"), frite_document("floursack/animated.xml")};
    if (docs[0].empty()) {
        test::skip("../shared/data/frite is absent");
        return;
    }
    size_t paths = 0;
    double worst = 0, worst_start = 0, worst_end = 0;
    for (const std::string& path : docs) {
        Warnings w;
        const Scene scene = scene_from_frite(read_frite(path, w), path);
        for (const std::string& n : w.notes()) CHECK(n.find("ignoring <trajs>") == std::string::npos);
        for (const LayerTrack& track : scene.layers)
            for (size_t i = 0; i < track.intervals.size(); ++i) {
                const IntervalSpec& iv = track.intervals[i];
                if (!iv.lattice) continue;
                const long frames = track.keys[i + 1].frame - track.keys[i].frame;
                for (size_t u = 0; u < iv.lattice->unit_count(); ++u) {
                    const LatticeUnit& unit = iv.lattice->unit(u);
                    for (const MotionPath& m : unit.paths) {
                        ++paths;
                        const Quad& q = unit.lattice.quads[size_t(m.quad)];
                        // The path starts where the point is on the first key.
                        worst_start = std::max(worst_start, glm::distance(bilinear(unit.lattice.first, q, m.u, m.v), m.bezier[0]));
                        worst_end = std::max(worst_end, glm::distance(bilinear(unit.lattice.second, q, m.u, m.v), m.bezier[3]));
                        for (long f = 0; f <= frames; ++f) {
                            const double t = iv.spacing(double(f) / double(frames));
                            const Vec2 at = bilinear(iv.lattice->vertices_at(u, t), q, m.u, m.v);
                            const double off = glm::distance(at, m.at(unit.spacing(t), t));
                            INFO(path << " interval " << i << " unit " << u << " frame " << f);
                            CHECK(off < 0.5);
                            worst = std::max(worst, off);
                        }
                    }
                }
            }
    }
    std::printf("trajectories: %zu paths, largest distance from the path %.2e px; its ends from the point on the keys "
                "%.2f, %.2f px\n", paths, worst, worst_start, worst_end);
    CHECK(worst_start < 0.01);  // the paths start and end where the points are on the keys
    CHECK(worst_end < 0.01);
    CHECK(paths == 63);  // walk 50, cacarosa 5, floursack 8
}

TEST_CASE("the flour sack keeps its keys' ink through the impact", "[app][frite][shared][paths]") {
    Scene scene;
    if (!shared_frite_scene("floursack/animated.xml", scene)) return;
    const SequenceResult r = run_on_two_threads(scene, true);
    size_t measured = 0;
    for (const OutputFrame& f : r.frames) {
        const LayerFrame& lf = f.layers[0];
        if (f.info.frame < 3 || f.info.frame > 14 || lf.state != LayerState::Inbetween) continue;
        INFO("frame " << f.info.frame);
        // Frame 10 (t = 1/6 of 9 -> 15) rendered 18% below its keys before
        // visibility, paths and the parts' own time.
        CHECK(lf.synthesis.ink_ratio >= 0.92);
        CHECK(lf.synthesis.ink_ratio <= 1.08);
        ++measured;
    }
    CHECK(measured == 11);  // frames 3-8 and 10-14 (9 is a key)
}
