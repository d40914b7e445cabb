#include "app/key_candidates.h"

#include <cmath>
#include <optional>

#include "core/job_pool.h"
#include "core/rng.h"
#include "geom/resample.h"
#include "geom/visibility.h"

namespace ib {

std::vector<Stroke> prepare_key_strokes(const std::vector<Stroke>& strokes, double max_segment) {
    std::vector<Stroke> out;
    for (const Stroke& s : strokes) {
        if (!(arc_length(s) > 0)) continue;
        Stroke p = s;
        subdivide_long_segments(p, max_segment);
        if (!has_visibility(p)) {
            p.visibility.clear();
            out.push_back(std::move(p));
            continue;
        }
        // Pieces each visible in one run (geom/visibility.h): a candidate
        // is then cut to one polyline at any t.
        for (Stroke& piece : split_for_visibility(p)) out.push_back(std::move(piece));
    }
    return out;
}

namespace {

std::vector<Candidate> candidates_of_key(const Scene& scene, size_t l, size_t k, const std::vector<Stroke>& prepared,
                                         const SynthesisParams& params, const GridSpec& grid) {
    const CandidateParams& cp = params.candidates;
    const std::optional<SegmentIndex> key_ink =
        std::isfinite(cp.max_ink_offset) ? std::optional<SegmentIndex>(key_ink_index(prepared)) : std::nullopt;
    std::vector<Candidate> out;
    uint64_t piece = 0;  // a stroke split for visibility: the pieces after its first
    for (size_t i = 0; i < prepared.size(); ++i) {
        const Stroke& s = prepared[i];
        piece = i > 0 && prepared[i - 1].id == s.id ? piece + 1 : 0;
        const uint64_t seed = piece == 0
                                  ? hash_key({scene.seed, 0x63616e64u /* "cand" */, l, k, uint64_t(int64_t(s.id))})
                                  : hash_key({scene.seed, 0x63616e64u, l, k, uint64_t(int64_t(s.id)), piece});
        std::vector<Candidate> c =
            generate_candidates({s, int(i), key_ink ? &*key_ink : nullptr}, grid, params.density, cp, seed);
        out.insert(out.end(), std::make_move_iterator(c.begin()), std::make_move_iterator(c.end()));
    }
    return out;
}

}  // namespace

KeyCandidates make_key_candidates(const Scene& scene, const std::vector<RunJob>& keys, const SynthesisParams& params,
                                  int threads) {
    const GridSpec grid = density_grid(scene);
    KeyCandidates out;
    out.prepared.resize(scene.layers.size());
    out.candidates.resize(scene.layers.size());
    for (size_t l = 0; l < scene.layers.size(); ++l) {
        out.prepared[l].resize(scene.layers[l].keys.size());
        out.candidates[l].resize(scene.layers[l].keys.size());
    }
    run_jobs(keys.size(), threads, [&](size_t j) {
        const size_t l = keys[j].layer, k = keys[j].index;
        out.prepared[l][k] = prepare_key_strokes(scene.layers[l].keys[k].strokes, scene.max_segment);
        out.candidates[l][k] = candidates_of_key(scene, l, k, out.prepared[l][k], params, grid);
    });
    for (const RunJob& key : keys) {
        out.candidate_count += out.candidates[key.layer][key.index].size();
        out.key_stroke_count += out.prepared[key.layer][key.index].size();
    }
    return out;
}

}  // namespace ib
