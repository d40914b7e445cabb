// The review (app/review.h; docs/metrics.md, "Review"): its reasons and
// summary, and its calibration on the labelled set of tests/data/review.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/frite_scene.h"
#include "app/review.h"
#include "app/scene.h"
#include "app/scene_file.h"
#include "app/sequence.h"
#include "io/frite_reader.h"
#include "support.h"

using namespace ib;

TEST_CASE("review reasons name the number that tripped them", "[app][review]") {
    ReviewSignals s;
    s.measured = true;
    s.keys_length = 1000;
    s.ink_drawn = s.ink_target = 1;
    CHECK_FALSE(review_frame(s, std::nullopt, 0, 0).flagged());
    s.ghosting = 14.2;
    s.folded_quads = 4;
    const Review r = review_frame(s, std::nullopt, 0, 0);
    CHECK(r.text() == "ghosting=14 px;lattice_fold=4 quads");
    // A speck of a drawing is judged only on where it lies.
    s.keys_length = 20;
    CHECK(review_frame(s, std::nullopt, 0, 0).text() == "ghosting=14 px");
    // Visibility: what one key shows and the other does not is the author's.
    s.keys_length = 1000;
    s.visibility = true;
    CHECK(review_frame(s, std::nullopt, 0, 0).text() == "lattice_fold=4 quads");
    // Popping is a spike: large, and much larger than the step before.
    s = ReviewSignals{};
    s.measured = true;
    s.keys_length = 1000;
    CHECK(review_frame(s, std::nullopt, 0.6, 0.1).text() == "popping=0.6");
    CHECK_FALSE(review_frame(s, std::nullopt, 0.6, 0.3).flagged());
    IntervalRegistration reg;
    reg.in_place.mean = 30;
    CHECK(review_frame(s, reg, 0, 0).text() == "registration=30 px");
}

TEST_CASE("the review's summary groups runs of frames by their reasons", "[app][review]") {
    Review fold, ghost;
    fold.reasons.push_back({"lattice_fold", 4, "quads"});
    ghost.reasons.push_back({"ghosting", 14, "px"});
    CHECK(review_summary({9, 10, 11, 12, 13}, {Review{}, fold, ghost, ghost, Review{}}) ==
          "3 of 5 frames need review: 10 (lattice_fold), 11, 12 (ghosting)");
    CHECK(review_summary({1, 2}, {Review{}, Review{}}) == "0 of 2 frames need review");
    CHECK(review_summary({1, 2}, {Review{}, fold}) == "1 of 2 frames needs review: 2 (lattice_fold)");
    // Three or more consecutive frames read as a range; past 12 runs, a count.
    CHECK(review_summary({1, 2, 3, 4, 6, 7}, std::vector<Review>(6, ghost)) ==
          "6 of 6 frames need review: 1-4, 6, 7 (ghosting)");
    std::vector<long> many;
    std::vector<Review> alternating;
    for (long f = 1; f <= 30; ++f) {
        many.push_back(f);
        alternating.push_back(f % 2 ? fold : ghost);
    }
    const std::string line = review_summary(many, alternating);
    CHECK(line.rfind("30 of 30 frames need review: 1 (lattice_fold), 2 (ghosting), ", 0) == 0);
    CHECK_THAT(line, Catch::EndsWith("12 (ghosting), and 18 more"));
    Review both = fold;
    both.merge(ghost);
    both.merge(fold);
    CHECK(both.text() == "lattice_fold=4 quads;ghosting=14 px");
}

namespace {

using nlohmann::json;

// The case's edit of its scene (tests/data/review/labels.json).
void apply_edit(const json& edit, Scene& scene) {
    if (edit.is_null()) return;
    for (LayerTrack& track : scene.layers) {
        if (track.keys.size() < 2) continue;
        std::vector<Stroke>& key2 = track.keys[1].strokes;
        if (edit.contains("scale_key2")) {
            const double f = edit["scale_key2"].get<double>();
            Vec2 c(0, 0);
            size_t n = 0;
            for (const Stroke& s : key2)
                for (const Vec2& p : s.points) c += p, ++n;
            c /= double(n);
            for (Stroke& s : key2)
                for (Vec2& p : s.points) p = c + f * (p - c);
        }
        if (edit.contains("move_key2")) {
            const Vec2 d(edit["move_key2"][0].get<double>(), edit["move_key2"][1].get<double>());
            const double left_of = edit.value("move_key2_left_of", 1e300);
            for (Stroke& s : key2) {
                if (bbox(s.points).hi.x >= left_of) continue;
                for (Vec2& p : s.points) p += d;
            }
        }
        if (edit.value("mirror_key2", false) && !track.intervals.empty() && track.intervals[0].lattice) {
            // Key 2 mirrored with its lattice, so that it stays inside it.
            const BBox box = bbox(track.intervals[0].lattice->unit(0).lattice.second);
            for (Stroke& s : key2)
                for (Vec2& p : s.points) p.x = box.lo.x + box.hi.x - p.x;
        }
        for (IntervalSpec& spec : track.intervals) {
            if (edit.value("drop_lattices", false)) spec.lattice.reset();
            if (edit.contains("fold_second_lattice") && spec.lattice) {
                // The key-2 column of lattice points nearest x is carried past
                // the next column: the quads between them turn over.
                const double x = edit["fold_second_lattice"].get<double>();
                std::vector<LatticeUnit> units;
                for (size_t u = 0; u < spec.lattice->unit_count(); ++u) {
                    LatticeUnit unit = spec.lattice->unit(u);
                    const double cell = unit.lattice.cell;
                    for (size_t v = 0; v < unit.lattice.first.size(); ++v)
                        if (std::fabs(unit.lattice.first[v].x - x) < 0.5 * cell) unit.lattice.second[v].x += 1.6 * cell;
                    units.push_back(std::move(unit));
                }
                spec.lattice = std::make_shared<const LatticeWarp>(std::move(units));
            }
            if (edit.value("mirror_second_lattice", false) && spec.lattice) {
                std::vector<LatticeUnit> units;
                for (size_t u = 0; u < spec.lattice->unit_count(); ++u) {
                    LatticeUnit unit = spec.lattice->unit(u);
                    const BBox box = bbox(unit.lattice.second);
                    for (Vec2& v : unit.lattice.second) v.x = box.lo.x + box.hi.x - v.x;
                    units.push_back(std::move(unit));
                }
                spec.lattice = std::make_shared<const LatticeWarp>(std::move(units));
            }
        }
    }
}

// Whether the case labels frame f (interpolation time t) as one a person would send back.
bool labelled_bad(const json& bad, long f, double t) {
    if (bad.is_string()) return bad.get<std::string>() == "all";
    if (bad.contains("t")) return t >= bad["t"][0].get<double>() && t <= bad["t"][1].get<double>();
    for (const json& x : bad["frames"])
        if (x.get<long>() == f) return true;
    return false;
}

}  // namespace

TEST_CASE("the review flags the labelled set's bad frames and spares its good ones", "[app][review][slow]") {
    std::ifstream in(test::source_path("tests/data/review/labels.json"));
    const json labels = json::parse(in);
    size_t bad = 0, bad_flagged = 0, good = 0, good_flagged = 0, skipped = 0;
    for (const json& c : labels["cases"]) {
        Warnings w;
        Scene scene;
        if (c.contains("frite")) {
            const std::string path = std::string(INBETWEEN_SHARED_DIR) + "/data/frite/" + c["frite"].get<std::string>();
            if (!std::ifstream(path)) {
                ++skipped;
                continue;
            }
            scene = scene_from_frite(read_frite(path, w), path);
        } else {
            scene = load_scene_file(test::source_path(c["scene"].get<std::string>()), w);
        }
        apply_edit(c.value("edit", json()), scene);
        const SequenceResult result = run_sequence(scene, RunRequest{});
        size_t case_bad = 0, case_flagged = 0, case_frames = 0;
        for (const OutputFrame& f : result.frames) {
            if (!f.reviewed) continue;
            double t = 0;
            for (const LayerFrameInfo& l : f.info.layers) t = std::max(t, l.t);
            const bool is_bad = labelled_bad(c["bad"], f.info.frame, t);
            ++case_frames;
            case_bad += is_bad;
            case_flagged += f.review.flagged();
            (is_bad ? bad : good) += 1;
            (is_bad ? bad_flagged : good_flagged) += f.review.flagged();
        }
        std::printf("review: %-90s %3zu frames, %3zu labelled bad, %3zu flagged\n", c["name"].get<std::string>().c_str(),
                    case_frames, case_bad, case_flagged);
    }
    const double recall = bad ? double(bad_flagged) / double(bad) : 0.0;
    const double false_flags = good ? double(good_flagged) / double(good) : 0.0;
    std::printf("review: %zu bad frames, %zu flagged (recall %.3f); %zu good frames, %zu flagged (%.3f); %zu cases skipped\n",
                bad, bad_flagged, recall, good, good_flagged, false_flags, skipped);
    CHECK(bad >= 40);
    CHECK(good + bad >= 40);
    CHECK(recall >= 0.9);
    CHECK(false_flags <= 0.05);
}
