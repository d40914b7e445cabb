#include "synth/interval.h"

#include <algorithm>
#include <chrono>
#include <climits>

#include "core/error.h"
#include "core/rng.h"
#include "synth/profile_timer.h"

namespace ib {

namespace {

// A candidate's state across the frames of the interval (Sec. 3.4).
struct History {
    bool present = false;     // selected at the previous frame
    int last_present = INT_MIN / 2;  // last frame index it was selected at
    int forced_until = -1;    // kept (Δa) through this frame index
};

struct SideData {
    const KeyLayerInput* key = nullptr;
    std::vector<Embedding> stroke_embeddings;
    std::vector<Embedding> candidate_embeddings;
};

}  // namespace

std::vector<FrameSynthesis> synthesize_interval(const KeyLayerInput& first, const KeyLayerInput& second,
                                                const IntervalWarp& registration, const GridSpec& grid,
                                                const std::vector<double>& times, const SynthesisParams& params,
                                                uint64_t seed, SynthesisProfile* profile, DensityEngine* engine_in) {
    PhaseTimer timer(profile);
    // The CPU reference unless the caller brings another engine (GL).
    std::unique_ptr<DensityEngine> own_engine;
    if (!engine_in) own_engine = std::make_unique<CpuDensityEngine>(grid, params.density);
    DensityEngine& engine = engine_in ? *engine_in : *own_engine;
    const Strategy& strategy = params.strategy;
    const DensityParams& dp = params.density;
    SideData sides[2];
    sides[0].key = &first;
    sides[1].key = &second;
    const Warp& warp = *registration.warp;
    for (int k = 0; k < 2; ++k) {
        const KeySide side = KeySide(k);
        const std::vector<Stroke>& strokes = *sides[k].key->strokes;
        for (const Stroke& s : strokes) {
            const int wanted = registration.unit_for(side, s.id);
            Embedding e = warp.embed(side, s.points, wanted);
            if (e.unit < 0 && wanted == kAnyUnit && registration.require_unit) {
                // No unit holds any of its points: extrapolate from the first
                // unit, or report the stroke.
                e = warp.embed(side, s.points, 0);
                if (e.unit < 0) e.first_outside = -1;
                else if (e.first_outside < 0) e.first_outside = 0;
            }
            if (e.unit >= 0 && e.first_outside >= 0 && !registration.allow_outside) {
                const Vec2 p = s.points[size_t(e.first_outside)];
                throw input_error(FileLoc{sides[k].key->source},
                                  "stroke " + std::to_string(s.id) + " point " + std::to_string(e.first_outside) +
                                      " (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                      ") lies outside every quad of its lattice (use --extend-lattice to extrapolate)");
            }
            sides[k].stroke_embeddings.push_back(std::move(e));
        }
        // Candidates are embedded like their key strokes, in the same unit.
        for (const Candidate& c : *sides[k].key->candidates)
            sides[k].candidate_embeddings.push_back(
                warp.embed(side, c.points, sides[k].stroke_embeddings[size_t(c.key_stroke_index)].unit));
    }
    const size_t n0 = first.candidates->size(), n1 = second.candidates->size();
    const size_t ncand = n0 + n1;
    auto candidate_of = [&](size_t g) -> const Candidate& {
        return g < n0 ? (*first.candidates)[g] : (*second.candidates)[g - n0];
    };
    auto ref_of = [&](size_t g) {
        const int key_stroke = candidate_of(g).key_stroke_index;
        return g < n0 ? CandidateRef{KeySide::First, int(g), key_stroke}
                      : CandidateRef{KeySide::Second, int(g - n0), key_stroke};
    };
    auto key_stroke_of = [&](size_t g) -> const Stroke& {
        const int side = g < n0 ? 0 : 1;
        return (*sides[side].key->strokes)[size_t(candidate_of(g).key_stroke_index)];
    };

    std::vector<History> history(ncand);
    std::vector<FrameSynthesis> frames;
    frames.reserve(times.size());
    std::vector<FrameCandidate> cands(ncand);
    std::vector<std::vector<Vec2>> warped_keys[2];
    DensityMap target(grid), attribute(grid), initial_target(grid), naive_attribute(grid);
    // Candidate positions at the previous frame, for the reference flow.
    std::vector<std::vector<Vec2>> previous(ncand);
    {
        const std::unique_ptr<FrameWarp> at0 = warp.at(0.0);
        for (size_t g = 0; g < ncand; ++g)
            at0->apply(g < n0 ? sides[0].candidate_embeddings[g] : sides[1].candidate_embeddings[g - n0], previous[g]);
    }

    for (size_t f = 0; f < times.size(); ++f) {
        const int fi = int(f);
        const double t = times[f];
        const auto started = std::chrono::steady_clock::now();
        FrameSynthesis out;
        out.t = t;
        timer.charge(&SynthesisProfile::other);
        if (profile) ++profile->frames;
        const std::unique_ptr<FrameWarp> frame_warp = warp.at(t);
        timer.charge(&SynthesisProfile::warping);

        // D* = (1 - t) D1(t) + t D2(t) from warped key strokes (Sec. 3.2),
        // stamped directly with weights 1 - t and t (the maps are linear in
        // the stamps); the thickness attribute map likewise, normalized by D*
        // when read.
        engine.clear();
        for (int k = 0; k < 2; ++k) {
            const double weight = k == 0 ? 1 - t : t;
            const std::vector<Stroke>& strokes = *sides[k].key->strokes;
            warped_keys[k].resize(strokes.size());
            for (size_t i = 0; i < strokes.size(); ++i) {
                std::vector<Vec2>& warped = warped_keys[k][i];
                frame_warp->apply(sides[k].stroke_embeddings[i], warped);
                out.key_length[k] += arc_length(warped);
                timer.charge(&SynthesisProfile::warping);
                if (weight > 0) engine.stamp(warped, weight, strokes[i].thickness);
                timer.charge(&SynthesisProfile::target_density);
            }
        }
        engine.read(initial_target, attribute);  // D* before synthesis, A*
        out.target_integral = initial_target.integral();
        SelectionTargets targets;
        targets.t = t;
        targets.key_length[0] = out.key_length[0];
        targets.key_length[1] = out.key_length[1];
        out.L_star = targets.L_star();
        timer.charge(&SynthesisProfile::target_density);

        // Warp every candidate to t.
        for (size_t g = 0; g < ncand; ++g) {
            const int side = g < n0 ? 0 : 1;
            const size_t local = side == 0 ? g : g - n0;
            FrameCandidate& fc = cands[g];
            fc.side = KeySide(side);
            frame_warp->apply(sides[side].candidate_embeddings[local], fc.points);
            fc.length = arc_length(fc.points);
            out.max_candidate_length = std::max(out.max_candidate_length, fc.length);
        }
        timer.charge(&SynthesisProfile::warping);

        // Temporal strategy: kept strokes (Δa) enter Ŝ first, perturbed by β;
        // strokes that disappeared less than Δd frames ago are excluded.
        std::vector<char> eligible(ncand, 1);
        std::vector<std::vector<Vec2>> kept_points;
        std::vector<size_t> kept_ids;
        for (size_t g = 0; g < ncand; ++g) {
            const History& h = history[g];
            if (h.present && h.forced_until >= fi) {
                eligible[g] = 0;
                std::vector<Vec2> pts = cands[g].points;
                if (strategy.beta > 0) {
                    Rng rng(hash_key({seed, 0x6265u /* "be" */, uint64_t(fi), g}));
                    const double b = strategy.beta;
                    const double L[4] = {rng.uniform(-b, b), rng.uniform(-b, b), rng.uniform(-b, b), rng.uniform(-b, b)};
                    pts = linear_perturbation(pts, L);
                }
                engine.stamp(pts, -1.0, 0.0);
                out.selected_length[g < n0 ? 0 : 1] += arc_length(pts);
                kept_points.push_back(std::move(pts));
                kept_ids.push_back(g);
            } else if (!h.present && fi - 1 - h.last_present < strategy.delta_d) {
                eligible[g] = 0;  // gap so far shorter than Δd
            }
        }

        timer.charge(&SynthesisProfile::selection);
        // Algorithm 1.
        const std::vector<int> picks =
            params.selection == Selection::Naive
                ? (engine.read(target, naive_attribute),
                   select_strokes_naive(cands, eligible, targets, dp, target, out.selected_length, profile,
                                       [&](DensityMap& d) {
                                           // D* from scratch: both keys' strokes, then Ŝ's kept strokes.
                                           std::fill(d.value.begin(), d.value.end(), 0.0);
                                           for (int k = 0; k < 2; ++k)
                                               for (const auto& w : warped_keys[k])
                                                   stamp_polyline_direct(w, dp, k == 0 ? 1 - t : t, d);
                                           for (const auto& kp : kept_points) stamp_polyline_direct(kp, dp, -1.0, d);
                                       }))
                : params.selection == Selection::Batched
                      ? select_strokes_batched(cands, eligible, targets, dp, params.batch, engine, out.selected_length, profile)
                      : select_strokes(cands, eligible, targets, engine, out.selected_length, profile);
        timer = PhaseTimer(profile);

        // Output strokes; thickness per point read from the interpolated map.
        auto emit = [&](size_t g, const std::vector<Vec2>& pts, bool kept) {
            const Stroke& key = key_stroke_of(g);
            const Candidate& cand = candidate_of(g);
            Stroke s;
            s.id = int(out.strokes.size());
            s.points = pts;
            s.color = key.color;
            s.from = {sides[g < n0 ? 0 : 1].key->key_index, cand.key_stroke_id, cand.index};
            std::vector<double> width(pts.size());
            double max_width = 0;
            for (size_t i = 0; i < pts.size(); ++i) {
                const double d = initial_target.at(pts[i]);
                const double thickness = d > 1e-12 ? attribute.at(pts[i]) / d : key.thickness;
                width[i] = thickness * key.pressure[i];
                max_width = std::max(max_width, width[i]);
            }
            s.thickness = max_width > 0 ? max_width : key.thickness;
            s.pressure.resize(pts.size());
            for (size_t i = 0; i < pts.size(); ++i) s.pressure[i] = max_width > 0 ? width[i] / max_width : key.pressure[i];
            std::vector<Vec2> v(pts.size());
            for (size_t i = 0; i < pts.size(); ++i) v[i] = cands[g].points[i] - previous[g][i];
            out.flow.push_back(std::move(v));
            out.strokes.push_back(std::move(s));
            out.refs.push_back(ref_of(g));
            out.kept.push_back(kept ? 1 : 0);
        };
        for (size_t k = 0; k < kept_ids.size(); ++k) emit(kept_ids[k], kept_points[k], true);
        for (int p : picks) emit(size_t(p), cands[size_t(p)].points, false);

        // Update histories: appearing strokes get their lifetime (Δa).
        std::vector<char> now(ncand, 0);
        for (size_t g : kept_ids) now[g] = 1;
        for (int p : picks) now[size_t(p)] = 1;
        for (size_t g = 0; g < ncand; ++g) {
            History& h = history[g];
            if (now[g]) {
                if (!h.present) {
                    int lifetime = strategy.delta_a - 1;  // further frames it must stay
                    if (f == 0 && !strategy.sync && strategy.delta_a > 0) {
                        // Desynchronized start: initial lifetimes in [0, Δa).
                        Rng rng(hash_key({seed, 0x6c69u /* "li" */, g}));
                        lifetime = int(rng.below(uint64_t(strategy.delta_a)));
                    }
                    h.forced_until = fi + lifetime;
                }
                h.last_present = fi;
            }
            h.present = now[g] != 0;
        }
        for (size_t g = 0; g < ncand; ++g) previous[g] = cands[g].points;
        timer.charge(&SynthesisProfile::other);
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        frames.push_back(std::move(out));
    }
    return frames;
}

}  // namespace ib
