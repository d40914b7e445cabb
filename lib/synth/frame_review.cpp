#include "synth/frame_review.h"

#include <algorithm>
#include <cmath>

#include "geom/proximity.h"
#include "synth/frame_diagnostics.h"
#include "synth/key_embedding.h"
#include "warp/lattice.h"

namespace ib {

namespace {

// Every 8th key point is asked; the ink it is asked against is thinned to
// every 2nd point (the coverage's, measured at every frame, to every 4th;
// ends kept). Key points lie 4 px apart (Scene::max_segment), so thinned
// polylines stay within a fraction of a pixel of smooth strokes, far inside
// the thresholds of docs/metrics.md.
constexpr size_t kQueryStride = 8;
constexpr size_t kLineStride = 2;
constexpr size_t kCoverageStride = 8;
constexpr size_t kCoverageLineStride = 4;

std::vector<Vec2> thinned(const std::vector<Vec2>& points, size_t stride) {
    std::vector<Vec2> out;
    out.reserve(points.size() / stride + 2);
    for (size_t i = 0; i < points.size(); i += stride) out.push_back(points[i]);
    if (!points.empty() && (points.size() - 1) % stride != 0) out.push_back(points.back());
    return out;
}

std::vector<std::vector<Vec2>> thinned_all(const std::vector<std::vector<Vec2>>& lines) {
    std::vector<std::vector<Vec2>> out;
    out.reserve(lines.size());
    for (const std::vector<Vec2>& l : lines) out.push_back(thinned(l, kLineStride));
    return out;
}

std::vector<const std::vector<Vec2>*> pointers(const std::vector<std::vector<Vec2>>& lines) {
    std::vector<const std::vector<Vec2>*> out;
    for (const std::vector<Vec2>& l : lines)
        if (!l.empty()) out.push_back(&l);
    return out;
}

// The q-th quantile (nearest rank) of `values`, which it reorders.
double quantile(std::vector<double>& values, double q) {
    if (values.empty()) return 0;
    const size_t k = std::min(values.size() - 1, size_t(std::max(1.0, std::ceil(q * double(values.size())))) - 1);
    std::nth_element(values.begin(), values.begin() + long(k), values.end());
    return values[k];
}

// The cosine of the turn at point j of `p` (1: straight on, -1: back);
// 1 where a segment is shorter than half a pixel (no direction to read).
double turn_cosine(const std::vector<Vec2>& p, size_t j) {
    const Vec2 a = p[j] - p[j - 1], b = p[j + 1] - p[j];
    const double la = glm::length(a), lb = glm::length(b);
    if (!(la >= 0.5 && lb >= 0.5)) return 1;
    return glm::dot(a, b) / (la * lb);
}

// Points off the grid's extent (the canvas and its density margin).
size_t off_grid(const std::vector<Vec2>& points, const GridSpec& grid) {
    const Vec2 hi = grid.origin + grid.h * Vec2(grid.nx, grid.ny);
    size_t n = 0;
    for (const Vec2& p : points)
        if (!(p.x >= grid.origin.x && p.y >= grid.origin.y && p.x <= hi.x && p.y <= hi.y)) ++n;
    return n;
}

double off_canvas_share(const PreparedFrame& pf, const FrameSynthesis& out, const GridSpec& grid) {
    size_t off = 0, total = 0, key_off = 0, key_total = 0;
    for (const Stroke& s : out.strokes) {
        off += off_grid(s.points, grid);
        total += s.points.size();
    }
    for (int k = 0; k < 2; ++k)
        for (const std::vector<Vec2>& l : pf.warped_keys[k]) {
            key_off += off_grid(l, grid);
            key_total += l.size();
        }
    const double frame_share = total > 0 ? double(off) / double(total) : 0.0;
    const double key_share = key_total > 0 ? double(key_off) / double(key_total) : 0.0;
    return std::max(0.0, frame_share - key_share);
}

// The length budget's reading of the ink ratio where there is no ink budget:
// L(Ŝ) against the keys' length at t, blended by t.
void length_ratio(const FrameSynthesis& out, ReviewSignals& r) {
    r.ink_target = (1 - out.t) * out.key_length[0] + out.t * out.key_length[1];
    r.ink_drawn = total_length(out.strokes);
}

// The length of the key strokes at t, each part's two keys blended at its time.
double blended_key_length(const IntervalLayout& layout, const PreparedFrame& pf) {
    double blended = 0;
    for (size_t p = 0; p < layout.parts().size(); ++p)
        for (int k = 0; k < 2; ++k) {
            const double w = k == 0 ? 1 - pf.part_t[p] : pf.part_t[p];
            for (size_t i : layout.parts()[p].strokes[k]) blended += w * pf.warped_key_length[k][i];
        }
    return blended;
}

// E_d (Eq. 12) read from lengths: a stroke's density integrates to its
// length times one constant wherever its stamps lie on the grid (the grid
// holds the canvas and the stamps' support around it), so |I[D*] - sum
// I[D_Ŝ]| / I[D*] is the frame's length against `blended`, its keys'
// (docs/metrics.md, "Review").
double length_density_error(double blended, const FrameSynthesis& out) {
    const double drawn = total_length(out.strokes);
    if (!(blended > 0)) return drawn > 0 ? 1.0 : 0.0;
    return std::fabs(blended - drawn) / blended;
}

}  // namespace

double ghosting_distance(const PreparedFrame& pf, size_t stride) {
    const std::vector<std::vector<Vec2>> lines[2] = {thinned_all(pf.warped_keys[0]), thinned_all(pf.warped_keys[1])};
    const std::vector<const std::vector<Vec2>*> ptrs[2] = {pointers(lines[0]), pointers(lines[1])};
    if (ptrs[0].empty() || ptrs[1].empty()) return 0;
    constexpr double kCell = 8;  // a compact window of cells (geom/proximity.h), searched ring by ring
    const SegmentIndex index[2] = {SegmentIndex(ptrs[0], kInkDistanceCap, kCell),
                                   SegmentIndex(ptrs[1], kInkDistanceCap, kCell)};
    std::vector<double> distances[2];  // from each key's ink to the other's
    for (int k = 0; k < 2; ++k)
        for (const std::vector<Vec2>& l : pf.warped_keys[k])
            for (size_t i = 0; i < l.size(); i += stride) distances[k].push_back(index[1 - k].distance(l[i]));
    // A tenth of each key's ink far from the other's is a part drawn in
    // another place (ink added to one key only is far one way only).
    const double two_sided = std::min(quantile(distances[0], 0.9), quantile(distances[1], 0.9));
    std::vector<double> both = distances[0];
    both.insert(both.end(), distances[1].begin(), distances[1].end());
    return std::max(quantile(both, 0.75), two_sided);
}

std::vector<double> review_part_coverage(const IntervalLayout& layout, const PreparedFrame& pf,
                                         const std::vector<Stroke>& strokes, size_t stride) {
    std::vector<std::vector<Vec2>> lines;
    lines.reserve(strokes.size());
    for (const Stroke& s : strokes) lines.push_back(thinned(s.points, kCoverageLineStride));
    return part_coverage(layout, pf, SegmentIndex(pointers(lines), kCoverageRadius), stride);
}

std::vector<std::vector<size_t>> inked_quads(const IntervalLayout& layout) {
    std::vector<std::vector<size_t>> out(layout.parts().size());
    for (size_t pi = 0; pi < layout.parts().size(); ++pi) {
        const Part& part = layout.parts()[pi];
        std::vector<char> inked;
        for (int k = 0; k < 2; ++k)
            for (size_t i : part.strokes[k]) {
                const Embedding& e = layout.key(k).stroke_embeddings[i];
                if (e.unit != part.unit) continue;
                for (int q : e.quad) {
                    if (q < 0) continue;
                    if (size_t(q) >= inked.size()) inked.resize(size_t(q) + 1, 0);
                    inked[size_t(q)] = 1;
                }
            }
        for (size_t q = 0; q < inked.size(); ++q)
            if (inked[q]) out[pi].push_back(q);
    }
    return out;
}

void lattice_shape_at(const IntervalLayout& layout, const PreparedFrame& pf,
                      const std::vector<std::vector<size_t>>& inked, int& folded, double& stretch) {
    folded = 0;
    stretch = 1;
    for (size_t pi = 0; pi < layout.parts().size() && pi < inked.size(); ++pi) {
        const FrameWarp::UnitShape shape = pf.warp->unit_shape(layout.parts()[pi].unit);
        if (!shape.lattice) continue;
        const Lattice& lattice = *shape.lattice;
        const double tp = pf.part_t[pi];
        for (size_t q : inked[pi]) {
            if (q >= lattice.quads.size()) continue;
            const Quad& quad = lattice.quads[q];
            // Key 1's configuration is the rest shape (the lattice reader
            // refuses its folds). A quad turned over in key 2's tangles the
            // key-2 strokes embedded in it at every t they are warped to.
            const double a1 = quad_twice_area(lattice.first, quad), a2 = quad_twice_area(lattice.second, quad);
            if (!(a1 > 0) || quad_is_bowtie(lattice.first, quad)) continue;
            const double at = quad_twice_area(*shape.vertices, quad);
            if (!(at > 0) || quad_is_bowtie(*shape.vertices, quad) || !(a2 > 0) || quad_is_bowtie(lattice.second, quad)) {
                ++folded;
                continue;
            }
            const double blended = (1 - tp) * a1 + tp * a2;
            if (!(blended > 0)) continue;
            const double ratio = at / blended;
            stretch = std::max(stretch, std::max(ratio, 1 / ratio));
        }
    }
}

int tangled_strokes(const IntervalLayout& layout, const FrameSynthesis& out) {
    constexpr double kBack = -0.8660254037844386;  // cos 150°
    constexpr double kGentle = 0.5;                // cos 60°
    int tangled = 0;
    for (size_t s = 0; s < out.strokes.size() && s < out.refs.size(); ++s) {
        const std::vector<Vec2>& p = out.strokes[s].points;
        const std::vector<Stroke>& keys = layout.key_strokes(int(out.refs[s].side));
        const size_t ks = size_t(out.refs[s].key_stroke);
        if (ks >= keys.size() || keys[ks].points.size() != p.size()) continue;  // cut by its visibility
        const std::vector<Vec2>& key = keys[ks].points;
        for (size_t j = 1; j + 1 < p.size(); ++j)
            if (turn_cosine(p, j) < kBack && turn_cosine(key, j) > kGentle) {
                ++tangled;
                break;
            }
    }
    return tangled;
}

ReviewMeter::ReviewMeter(const IntervalLayout& layout, const GridSpec& grid, size_t frames)
    : layout_(layout), grid_(grid), inked_(inked_quads(layout)) {
    if (layout.has_visibility() || frames <= size_t(kGhostSamples) + 1) return;
    PreparedFrame sample;
    for (int j = 0; j <= kGhostSamples; ++j) {
        const std::unique_ptr<FrameWarp> warp = layout.warp().at(double(j) / kGhostSamples);
        for (int k = 0; k < 2; ++k) warp_embedded(*warp, layout.key(k).stroke_embeddings, sample.warped_keys[k]);
        ghost_samples_.push_back(ghosting_distance(sample, kQueryStride));
    }
}

double ReviewMeter::ghosting_at(const PreparedFrame& pf) const {
    if (ghost_samples_.empty()) return ghosting_distance(pf, kQueryStride);
    const double x = std::clamp(pf.t, 0.0, 1.0) * kGhostSamples;
    const size_t j = std::min(size_t(x), size_t(kGhostSamples) - 1);
    const double f = x - double(j);
    return (1 - f) * ghost_samples_[j] + f * ghost_samples_[j + 1];
}

void ReviewMeter::measure(const PreparedFrame& pf, FrameSynthesis& out) const {
    ReviewSignals& r = out.review;
    r.measured = true;
    r.ghosting = ghosting_at(pf);
    const std::vector<double> coverage = review_part_coverage(layout_, pf, out.strokes, kCoverageStride);
    r.coverage = coverage.empty() ? 1.0 : *std::min_element(coverage.begin(), coverage.end());
    lattice_shape_at(layout_, pf, inked_, r.folded_quads, r.stretch);
    r.tangles = tangled_strokes(layout_, out);
    r.off_canvas = off_canvas_share(pf, out, grid_);
    if (!(r.ink_target > 0)) length_ratio(out, r);
    r.keys_length = blended_key_length(layout_, pf);
    r.density_error = length_density_error(r.keys_length, out);
    r.visibility = layout_.has_visibility();
}

}  // namespace ib
