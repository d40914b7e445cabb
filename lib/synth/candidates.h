// Candidate strokes (paper Sec. 3.1, Eq. 1-2, Fig. 3): linear perturbations
// about the median point, sliding along the stroke with tangent alignment,
// then density-based filtering; the key stroke itself is always a candidate.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "density/grid.h"
#include "geom/proximity.h"
#include "geom/stroke.h"

namespace ib {

struct CandidateParams {
    int per_stroke = 20;           // N linear perturbations per key stroke
    double linear_range = 0.1;     // entries of L uniform in [-0.1, 0.1] (Eq. 1)
    double slide_fraction = 0.25;  // sliding restricted to a quarter of the length (Eq. 2)
    double min_coverage = 0.95;    // share of points that must lie on the key stroke's density
    // Where D_S counts as "non-zero" (Sec. 3.1, Fig. 3c): D_S(x) > level * max D_S.
    // 0 is the paper's literal rule, which with a 3-sigma stamp keeps nearly
    // every perturbation; the default keeps about 44% of them, as in the paper's Table 2 (docs/method.md).
    double filter_level = 0.45;
    // Ink filter (not in the paper; docs/method.md, "Tight inbetweens"): a
    // perturbation is kept only when its mean distance to the key's ink (all
    // strokes of its key layer, in the key's configuration) is at most this
    // many px, so that candidates lie where the artist put ink. Infinity:
    // off (the paper's candidates).
    double max_ink_offset = 0.25;
};

// One candidate stroke in the configuration of its key; it has the key
// stroke's point count (so strokes of one key stroke can be matched point to
// point, paper Sec. 4 Eq. 5) and its pressure profile.
struct Candidate {
    int key_stroke_index = 0;  // index in the key layer's strokes
    int key_stroke_id = 0;
    int index = 0;             // 0: the key stroke itself; 1..: perturbations in generation order
    std::vector<Vec2> points;
    double ink_offset = 0;     // mean distance of its points to the key's ink, px (capped at kInkOffsetCap)
};

// Eq. 1: x'_i = (I + L)(x_i - x_m) + x_m for a 2x2 matrix L (row-major
// l00 l01 l10 l11) about the median point m = |S| / 2.
std::vector<Vec2> linear_perturbation(const std::vector<Vec2>& points, const double L[4]);

// Unit tangent at point i (central difference, one-sided at the ends).
Vec2 tangent_at(const std::vector<Vec2>& points, size_t i);

// Eq. 2: moves the stroke so that its median point lands on point j with the
// tangent at the median aligned to the tangent at j.
std::vector<Vec2> slide(const std::vector<Vec2>& points, size_t j);

// Ink offsets are measured up to this distance, px.
constexpr double kInkOffsetCap = 32.0;

// The key's ink for the ink filter: every stroke of its layer.
SegmentIndex key_ink_index(const std::vector<Stroke>& key_strokes);

// A key stroke to perturb: the stroke, its index among its key's prepared
// strokes, and its key's ink for the ink filter (key_ink_index; null: the
// key stroke alone).
struct KeyStrokeSource {
    const Stroke& stroke;
    int index = 0;
    const SegmentIndex* key_ink = nullptr;
};

// Candidates of one key stroke, deterministic in `seed` (callers pass
// hash(seed, key, layer, stroke id)). The result starts with the key stroke.
std::vector<Candidate> generate_candidates(const KeyStrokeSource& key, const GridSpec& grid,
                                           const DensityParams& density, const CandidateParams& params, uint64_t seed);

}  // namespace ib
