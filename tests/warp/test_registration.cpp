#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "core/rng.h"
#include "geom/resample.h"
#include "warp/lattice_warp.h"
#include "warp/registration.h"
#include "io/drawing_file.h"
#include "support.h"

using namespace ib;

namespace {

using Deformation = std::function<Vec2(const Vec2&)>;

// A rough drawing of one closed shape on a 512-px canvas (centre 256, 256,
// radius about 160): `count` overlapping strokes, each an arc of the shape
// offset by up to `offset` px, drawn differently for each seed.
std::vector<Stroke> rough_shape(uint64_t seed, int count, double offset, const Deformation& deform) {
    Rng rng(seed);
    std::vector<Stroke> strokes;
    for (int k = 0; k < count; ++k) {
        const double a0 = rng.uniform(0, 2 * M_PI), span = rng.uniform(0.6, 1.4);
        const double dr = rng.uniform(-offset, offset);
        Stroke s;
        s.id = k;
        for (int i = 0; i <= 40; ++i) {
            const double a = a0 + span * i / 40.0;
            const double r = 160 * (1 + 0.18 * std::sin(3 * a) + 0.08 * std::cos(5 * a)) + dr;
            s.points.push_back(deform(Vec2(256 + r * std::cos(a), 256 + r * std::sin(a))));
        }
        s.pressure.assign(s.points.size(), 1.0);
        strokes.push_back(std::move(s));
    }
    return strokes;
}

// Mean distance between where the fitted lattice carries key 1's points and
// where the known deformation puts them (at t = 1 and, for the middle frame,
// t = 0.5 against the deformation applied halfway).
struct Errors {
    double at_key2 = 0, middle = 0;
    RegistrationFit fit, stiff_fit;
};

Errors register_and_measure(const Deformation& deform, const Deformation& half, const RegistrationParams& params = {}) {
    const Deformation none = [](const Vec2& p) { return p; };
    // The noise of the sample generator's rough keys (offset 3 px).
    const std::vector<Stroke> key1 = rough_shape(1, 48, 3, none);
    const std::vector<Stroke> key2 = rough_shape(2, 40, 3, deform);  // other strokes, other count
    const Registration r = register_keys(key1, key2, params);
    LatticeWarp warp({LatticeUnit{r.lattice, {}, {}}});
    Errors e;
    e.fit = r.fit;
    e.stiff_fit = r.stiff_fit;
    size_t n = 0;
    const auto at1 = warp.at(1.0), at_half = warp.at(0.5);
    for (const Stroke& s : key1) {
        const Embedding emb = warp.embed(KeySide::First, s.points, 0);
        std::vector<Vec2> p1, ph;
        at1->apply(emb, p1);
        at_half->apply(emb, ph);
        for (size_t i = 0; i < s.points.size(); ++i) {
            e.at_key2 += glm::distance(p1[i], deform(s.points[i]));
            e.middle += glm::distance(ph[i], half(s.points[i]));
            ++n;
        }
    }
    e.at_key2 /= double(n);
    e.middle /= double(n);
    return e;
}

// y += k (x - 256)^2: a smooth bend, 38 px at the shape's sides for k = 0.0015.
Deformation bend(double k) {
    return [=](const Vec2& p) { return Vec2(p.x, p.y + k * (p.x - 256) * (p.x - 256)); };
}

Deformation rotation(double degrees, double scale_x = 1, double scale_y = 1, Vec2 shift = {0, 0}) {
    const double a = degrees * M_PI / 180;
    return [=](const Vec2& p) {
        const Vec2 d = p - Vec2(256, 256);
        const Vec2 s(d.x * scale_x, d.y * scale_y);
        return Vec2(256, 256) + Vec2(std::cos(a) * s.x - std::sin(a) * s.y, std::sin(a) * s.x + std::cos(a) * s.y) + shift;
    };
}

}  // namespace

TEST_CASE("registration recovers known deformations of a rough drawing", "[warp][registration]") {
    struct Case {
        const char* name;
        Deformation full, half;
    };
    const Case cases[] = {
        {"shift (120, 40)", rotation(0, 1, 1, {120, 40}), rotation(0, 1, 1, {60, 20})},
        {"rotation 60", rotation(60), rotation(30)},
        {"rotation 90", rotation(90), rotation(45)},
        {"scale 1.3 x 0.8", rotation(0, 1.3, 0.8), rotation(0, 1.15, 0.9)},
    };
    // Measured 1.96 to 2.17 px at key 2, 0.99 to 1.25 px in the middle frame
    // (the keys' strokes are offset by up to 3 px each, so ink lands on ink
    // about 2 px from where the known deformation puts it: E|U1 - U2| = 2 px
    // for two offsets uniform in [-3, 3]). The 2 px at key 2 holds
    // but for the scale (2.17): the flexible levels that the Frite documents
    // need (docs/method.md, "Automatic registration") follow key 2's own
    // rough ink (1.67 to 1.82 px with the stiff levels alone, whose middle
    // frames were 0.85 to 2.52 px).
    for (const Case& c : cases) {
        const Errors e = register_and_measure(c.full, c.half);
        INFO(c.name << ": at key 2 " << e.at_key2 << " px, middle " << e.middle << " px, fit " << e.fit.mean << " / "
                    << e.fit.p95);
        CHECK(e.at_key2 < 2.3);
        CHECK(e.middle < 2.0);
        CHECK_FALSE(poor_fit(e.stiff_fit, 32));
    }
}

TEST_CASE("a smooth bend is fitted better than left in place, though points slide", "[warp][registration]") {
    // y += 0.0015 (x - 256)^2, 38 px at the shape's sides. Not met: the 2 px
    // target; points slide along the strokes where the blob's sides run
    // with the bend (8.3 px at key 2, 4.1 px in the middle frame; 9.0 and
    // 4.6 with point-to-point pairs, 15.8 before the outlier floor and the
    // coarse lattice, docs/method.md, "Automatic registration").
    // What holds: the fitted ink lands on key 2 (0.98 px) far closer than
    // the keys as they are (9.3 px).
    const Errors e = register_and_measure(bend(0.0015), bend(0.00075));
    const Deformation none = [](const Vec2& p) { return p; };
    const Registration r = register_keys(rough_shape(1, 48, 3, none), rough_shape(2, 40, 3, bend(0.0015)));
    INFO("bend: at key 2 " << e.at_key2 << " px, middle " << e.middle << " px, fit " << r.fit.mean << ", in place "
                           << r.identity_fit.mean);
    CHECK(r.fit.mean < 0.5 * r.identity_fit.mean);
    CHECK(e.at_key2 < 10);
    CHECK(e.middle < 5);
    // Pairs that pin points across key 2's strokes more than along them let
    // the lattice carry the bend further than point-to-point pairs (9.0 px).
    RegistrationParams point_to_point;
    point_to_point.point_to_line = 0;
    const Errors p2p = register_and_measure(bend(0.0015), bend(0.00075), point_to_point);
    INFO("point-to-point: at key 2 " << p2p.at_key2 << " px, middle " << p2p.middle << " px");
    CHECK(e.at_key2 < p2p.at_key2 - 0.5);
    CHECK(e.middle < p2p.middle);
}

TEST_CASE("identical keys register to the identity", "[warp][registration]") {
    const Deformation none = [](const Vec2& p) { return p; };
    const std::vector<Stroke> key = rough_shape(1, 40, 4, none);
    const Registration r = register_keys(key, key);
    double drift = 0;
    for (size_t v = 0; v < r.lattice.first.size(); ++v) drift = std::max(drift, glm::distance(r.lattice.first[v], r.lattice.second[v]));
    CHECK(drift < 1e-6);
    CHECK(r.fit.mean < 1e-6);
}

TEST_CASE("a key 2 of another object gives a poor fit, not a crash", "[warp][registration]") {
    const Deformation none = [](const Vec2& p) { return p; };
    const std::vector<Stroke> key1 = rough_shape(1, 40, 4, none);
    // A cross of rough lines over the same extent: no shape-preserving map
    // takes the closed shape onto it.
    std::vector<Stroke> key2;
    Rng rng(9);
    for (int k = 0; k < 20; ++k) {
        Stroke s;
        const double o = rng.uniform(-4, 4);
        for (int i = 0; i <= 30; ++i) {
            const double u = 96 + 320.0 * i / 30;
            s.points.push_back(k % 2 ? Vec2(u, 256 + o) : Vec2(256 + o, u));
        }
        s.pressure.assign(s.points.size(), 1.0);
        key2.push_back(s);
    }
    const Registration r = register_keys(key1, key2);
    for (const Vec2& v : r.lattice.second) REQUIRE(std::isfinite(v.x + v.y));
    // Judged after the stiff levels: the softest lattice folds the ring onto
    // the cross (its residual is then under the poor-fit line).
    CHECK(poor_fit(r.stiff_fit, 32));
    // Empty keys: the identity, no crash.
    CHECK(register_keys({}, key2).lattice.quads.empty());
}

TEST_CASE("a straight or symmetric drawing registers with the least motion, not turned over", "[registration][warp]") {
    // A line fits itself reversed as well as in place, and a circle fits
    // itself at any angle: of the fits that are about as good, the one
    // that moves the drawing least is the one meant.
    auto line = [](Vec2 a, Vec2 b) {
        Stroke s;
        for (int i = 0; i <= 60; ++i) s.points.push_back(a + (b - a) * (i / 60.0));
        s.pressure.assign(s.points.size(), 1.0);
        return s;
    };
    const std::vector<Stroke> key1 = {line({60, 60}, {400, 400})};
    const std::vector<Stroke> key2 = {line({100, 60}, {400, 480})};  // moved and turned a little
    const Registration r = register_keys(key1, key2);
    LatticeWarp warp({LatticeUnit{r.lattice, {}, {}}});
    const Embedding emb = warp.embed(KeySide::First, key1[0].points, 0);
    std::vector<Vec2> moved;
    warp.at(1.0)->apply(emb, moved);
    // Each end goes to the nearer end of key 2, not across.
    CHECK(glm::length(moved.front() - Vec2(100, 60)) < 30);
    CHECK(glm::length(moved.back() - Vec2(400, 480)) < 30);
    CHECK(r.fit.mean < 3);
}

TEST_CASE("a fit folds no quad on key 2, on any sample pair", "[warp][registration]") {
    // 01, 02 and 07 folded 2, 5 and 3 quads at the edge of their ink before
    // the fit unfolded them (docs/method.md, "Automatic registration").
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const char* sample : {"01_style", "02_style_change", "03_thickness", "04_moving", "06_table2", "07_table2_large"})
        pairs.emplace_back(std::string("samples/") + sample + "/key1.json", std::string("samples/") + sample + "/key2.json");
    for (const char* part : {"arm", "body"})
        for (int k = 0; k < 2; ++k)
            pairs.emplace_back("samples/05_multi_layer/" + std::string(part) + "_key" + std::to_string(k) + ".json",
                               "samples/05_multi_layer/" + std::string(part) + "_key" + std::to_string(k + 1) + ".json");
    for (const auto& [a, b] : pairs) {
        INFO(a << " -> " << b);
        Warnings w;
        const Drawing k1 = read_drawing_file(test::source_path(a), w), k2 = read_drawing_file(test::source_path(b), w);
        const Registration r = register_keys(k1.layers[0].strokes, k2.layers[0].strokes);
        CHECK(second_key_folds(r.lattice).empty());
        CHECK(r.fit.mean < 0.8 * r.identity_fit.mean);  // still a fit worth using
    }
}

TEST_CASE("a mirrored key registers without a fold: the lattice cannot turn over", "[warp][registration]") {
    // Key 2 is key 1 mirrored left to right: the best affine map turns every
    // quad over, so the fit is unfolded (stage 4) down to what the lattice
    // can carry without tangling.
    Rng rng(7);
    std::vector<Stroke> key1;
    for (int s = 0; s < 6; ++s) {
        Stroke st;
        const double y = 40 + 30 * s, tilt = rng.uniform(-20, 20);
        for (int i = 0; i <= 40; ++i) st.points.push_back(Vec2(40 + 4 * i + (s % 2) * 30, y + tilt * i / 40.0 + 0.02 * i * i));
        st.pressure.assign(st.points.size(), 1.0);
        key1.push_back(st);
    }
    std::vector<Stroke> key2 = key1;
    for (Stroke& st : key2)
        for (Vec2& p : st.points) p.x = 400 - p.x;
    const Registration r = register_keys(key1, key2);
    CHECK(!r.lattice.quads.empty());
    CHECK(second_key_folds(r.lattice).empty());
    CHECK(std::isfinite(r.fit.mean));
}

TEST_CASE("a fit does not depend on the threads it runs on", "[warp][registration]") {
    // Its start rotations and nearest-point queries run on params.threads;
    // each answer is made alone and gathered in order.
    Warnings w;
    const Drawing k1 = read_drawing_file(test::source_path("samples/06_table2/key1.json"), w);
    const Drawing k2 = read_drawing_file(test::source_path("samples/06_table2/key2.json"), w);
    RegistrationParams one, three;
    three.threads = 3;
    const Registration a = register_keys(k1.layers[0].strokes, k2.layers[0].strokes, one);
    const Registration b = register_keys(k1.layers[0].strokes, k2.layers[0].strokes, three);
    CHECK(a.lattice.second == b.lattice.second);
    CHECK(a.lattice.quads == b.lattice.quads);
    CHECK(a.fit.mean == b.fit.mean);
    CHECK(a.global_fit.p95 == b.global_fit.p95);
}
