#include "synth/frame_diagnostics.h"

#include <algorithm>

#include "geom/ink.h"
#include "geom/proximity.h"

namespace ib {

void measure_diagnostics(const IntervalLayout& layout, const SynthesisParams& params, const PreparedFrame& pf,
                         FrameSynthesis& out) {
    if (params.diagnostics) measure_coverage(layout, pf, out);
    if (params.ink_diagnostics) measure_ink(layout, pf, out);
}

namespace {

// The lengths of the key strokes a frame shows (a stroke hidden by its
// visibility has none, and is not one of them).
std::vector<double> shown_lengths(std::vector<double> lengths) {
    lengths.erase(std::remove(lengths.begin(), lengths.end(), 0.0), lengths.end());
    return lengths;
}

}  // namespace

// The frame's blend of the two keys: the parts' common time when they share
// one, else their own times weighted by their key strokes' length at t.
static double blend_time(const IntervalLayout& layout, const PreparedFrame& pf) {
    const std::vector<double>& times = pf.part_t;
    if (times.empty()) return pf.t;
    if (std::all_of(times.begin(), times.end(), [&](double tp) { return tp == times.front(); })) return times.front();
    double weighted = 0, total = 0;
    for (size_t p = 0; p < times.size(); ++p) {
        double length = 0;
        for (int k = 0; k < 2; ++k)
            for (size_t i : layout.parts()[p].strokes[k]) length += pf.warped_key_length[k][i];
        weighted += times[p] * length;
        total += length;
    }
    return total > 0 ? weighted / total : pf.t;
}

std::vector<double> part_coverage(const IntervalLayout& layout, const PreparedFrame& pf, const SegmentIndex& index,
                                  size_t stride, double* overall) {
    std::vector<double> shares;
    double all_near = 0, all_total = 0;
    for (size_t pi = 0; pi < layout.parts().size(); ++pi) {
        const Part& part = layout.parts()[pi];
        const double tp = pf.part_t[pi];
        double near = 0, total = 0;
        size_t shown[2] = {0, 0};  // key points the frame shows, per side
        for (int k = 0; k < 2; ++k) {
            const double w = k == 0 ? 1 - tp : tp;
            for (size_t i : part.strokes[k]) {
                const std::vector<Vec2>& points = pf.warped_keys[k][i];
                long hint = -1;  // the segment the stroke's previous point was near
                shown[k] += points.size();
                for (size_t j = 0; j < points.size(); j += stride) {
                    total += w;
                    if (index.near(points[j], hint)) near += w;
                }
            }
        }
        // A part one of whose keys shows nothing at t, by its visibility (it
        // appears or disappears) is the other key faded in or out by the
        // blend: only its share is drawn, by design; it is not judged (1).
        const bool one_sided = layout.has_visibility() && !part.strokes[0].empty() && !part.strokes[1].empty() &&
                               (shown[0] == 0 || shown[1] == 0);
        shares.push_back(total > 0 && !one_sided ? near / total : 1.0);
        all_near += near;
        all_total += total;
    }
    if (overall) *overall = all_total > 0 ? all_near / all_total : 1.0;
    return shares;
}

void measure_coverage(const IntervalLayout& layout, const PreparedFrame& pf, FrameSynthesis& out) {
    const double t = pf.t;
    std::vector<const std::vector<Vec2>*> lines;
    std::vector<double> lengths;
    for (const Stroke& s : out.strokes) {
        lines.push_back(&s.points);
        lengths.push_back(arc_length(s));
    }
    out.part_coverage = part_coverage(layout, pf, SegmentIndex(lines, kCoverageRadius), 1, &out.key_coverage);
    out.median_length = median_of(lengths);
    out.key_median_length = (1 - t) * median_of(shown_lengths(pf.warped_key_length[0])) +
                            t * median_of(shown_lengths(pf.warped_key_length[1]));
}

void measure_ink(const IntervalLayout& layout, const PreparedFrame& pf, FrameSynthesis& out) {
    std::vector<Stroke> keys[2];
    std::vector<const Stroke*> drawn[3];
    std::vector<const std::vector<Vec2>*> lines[3];
    for (int k = 0; k < 2; ++k) {
        for (size_t i = 0; i < layout.key_strokes(k).size(); ++i) keys[k].push_back(key_stroke_at(layout, pf, k, i));
        for (const Stroke& s : keys[k]) {
            drawn[k].push_back(&s);
            lines[k].push_back(&s.points);
        }
    }
    for (const Stroke& s : out.strokes) {
        drawn[2].push_back(&s);
        lines[2].push_back(&s.points);
    }
    // One scale for the three, so their ink compares (1 unless widths are hostile).
    std::vector<const Stroke*> all = drawn[0];
    all.insert(all.end(), drawn[1].begin(), drawn[1].end());
    all.insert(all.end(), drawn[2].begin(), drawn[2].end());
    const double scale = ink_scale_for(all, 2e7);
    const double t = blend_time(layout, pf);
    const double key_ink = (1 - t) * rendered_ink(drawn[0], scale) + t * rendered_ink(drawn[1], scale);
    out.ink_ratio = key_ink > 0 ? rendered_ink(drawn[2], scale) / key_ink : 1.0;

    std::vector<const std::vector<Vec2>*> both = lines[0];
    both.insert(both.end(), lines[1].begin(), lines[1].end());
    constexpr double kCell = 4;
    const SegmentIndex key_ink_index(both, kInkDistanceCap, kCell);
    const SegmentIndex first(lines[0], kInkDistanceCap, kCell), second(lines[1], kInkDistanceCap, kCell);
    out.ink_distance = mean_ink_distance(lines[2], key_ink_index);
    const double between = 0.5 * (mean_ink_distance(lines[0], second) + mean_ink_distance(lines[1], first));
    out.looseness = out.ink_distance / std::max(kMinKeyInkDistance, between);
}

}  // namespace ib
