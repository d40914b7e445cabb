#include "app/check_bounds.h"

#include <cmath>
#include <set>

#include "core/number_format.h"
#include "io/json_value.h"

namespace ib {

MetricsBounds parse_metrics_bounds(const std::string& text, const std::string& path) {
    const nlohmann::json j = parse_json(text, path);
    JsonObject o(JsonValue(j, path));
    MetricsBounds b;
    if (o.has("frames")) b.frames = o.get("frames").integer_in(0, 100000000);
    if (o.has("inbetween_rows")) b.inbetween_rows = o.get("inbetween_rows").integer_in(0, 100000000);
    if (o.has("key_rows")) b.key_rows = o.get("key_rows").integer_in(0, 100000000);
    if (o.has("review_max")) b.review_max = o.get("review_max").integer_in(0, 100000000);
    if (o.has("E_d_max")) b.E_d_max = o.get("E_d_max").number_in(0, 1e9);
    if (o.has("E_f_mean_max")) b.E_f_mean_max = o.get("E_f_mean_max").number_in(0, 1e9);
    if (o.has("key_coverage_min")) b.key_coverage_min = o.get("key_coverage_min").number_in(0, 1);
    if (o.has("part_coverage_min")) b.part_coverage_min = o.get("part_coverage_min").number_in(0, 1);
    if (o.has("ink_ratio_range")) {
        const JsonValue r = o.get("ink_ratio_range");
        if (r.array_size() != 2) r.fail("expected [low, high]");
        b.ink_ratio_range = std::make_pair(r.at(0).number_in(0, 1e9), r.at(1).number_in(0, 1e9));
        if (b.ink_ratio_range->first > b.ink_ratio_range->second) r.fail("low is above high");
    }
    if (o.has("golden_frames")) o.get("golden_frames");  // the bundled samples' committed frames (their suite)
    o.finish();
    return b;
}

std::vector<BoundCheck> check_bounds(const MetricsBounds& b, const std::vector<MetricsRow>& rows, size_t frame_count) {
    std::vector<BoundCheck> out;
    auto add = [&](const std::string& name, bool ok, const std::string& detail) { out.push_back({name, ok, detail}); };
    std::vector<const MetricsRow*> inbetween;
    long keys = 0;
    for (const MetricsRow& r : rows) {
        if (r.key) ++keys;
        else inbetween.push_back(&r);
    }
    if (b.frames) add("frames", long(frame_count) == *b.frames,
                      std::to_string(frame_count) + " frames, expected " + std::to_string(*b.frames));
    if (b.inbetween_rows) add("inbetween_rows", long(inbetween.size()) == *b.inbetween_rows,
                              std::to_string(inbetween.size()) + " rows, expected " + std::to_string(*b.inbetween_rows));
    if (b.key_rows) add("key_rows", keys == *b.key_rows,
                        std::to_string(keys) + " rows, expected " + std::to_string(*b.key_rows));
    double e_d = 0, e_f = 0, coverage = 1, part_coverage = 1, ink_lo = INFINITY, ink_hi = -INFINITY;
    for (const MetricsRow* r : inbetween) {
        e_d = std::max(e_d, r->E_d);
        e_f += r->E_f;
        coverage = std::min(coverage, r->key_coverage);
        part_coverage = std::min(part_coverage, r->part_coverage_min);
        if (r->has_ink) {
            ink_lo = std::min(ink_lo, r->ink_ratio);
            ink_hi = std::max(ink_hi, r->ink_ratio);
        }
    }
    if (!inbetween.empty()) e_f /= double(inbetween.size());
    if (b.review_max) {
        std::set<long> flagged;  // frames, whichever of their layers the review flagged
        for (const MetricsRow* r : inbetween)
            if (r->review) flagged.insert(r->frame);
        std::string detail = std::to_string(flagged.size()) + " frames flagged for review, at most " +
                             std::to_string(*b.review_max);
        if (!flagged.empty()) {
            detail += " (";
            for (auto it = flagged.begin(); it != flagged.end(); ++it)
                detail += (it == flagged.begin() ? "" : ", ") + std::to_string(*it);
            detail += ")";
        }
        add("review_max", long(flagged.size()) <= *b.review_max, detail);
    }
    // The run's values to 6 decimals (the metrics CSV's), the bounds as given.
    const auto num = [](double v) { return format_fixed(v, 6); };
    const auto bound = [](double v) { return format_shortest(v); };
    if (b.E_d_max) add("E_d_max", e_d < *b.E_d_max, "max E_d " + num(e_d) + ", bound " + bound(*b.E_d_max));
    if (b.E_f_mean_max)
        add("E_f_mean_max", e_f <= *b.E_f_mean_max, "mean E_f " + num(e_f) + ", bound " + bound(*b.E_f_mean_max));
    if (b.key_coverage_min)
        add("key_coverage_min", coverage >= *b.key_coverage_min,
            "least key coverage " + num(coverage) + ", bound " + bound(*b.key_coverage_min));
    if (b.part_coverage_min)
        add("part_coverage_min", part_coverage >= *b.part_coverage_min,
            "least part coverage " + num(part_coverage) + ", bound " + bound(*b.part_coverage_min));
    if (b.ink_ratio_range) {
        const auto [lo, hi] = *b.ink_ratio_range;
        const bool none = ink_lo > ink_hi;
        add("ink_ratio_range", none || (lo <= ink_lo && ink_hi <= hi),
            none ? "no ink ratios" : "ink ratio " + num(ink_lo) + " to " + num(ink_hi) + ", bounds " + bound(lo) + " to " +
                                         bound(hi));
    }
    return out;
}

}  // namespace ib
