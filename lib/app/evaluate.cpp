#include "app/evaluate.h"

#include "synth/key_embedding.h"

#include <algorithm>
#include <cmath>

#include <cstdio>

#include "app/metrics_rows.h"
#include "core/error.h"
#include "metrics/interval_metrics.h"
#include "synth/selection.h"

namespace ib {

std::vector<EvaluatedStrategy> parse_strategy_list(const std::string& text) {
    std::vector<EvaluatedStrategy> out;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t semi = text.find(';', start);
        std::string item = text.substr(start, semi == std::string::npos ? std::string::npos : semi - start);
        while (!item.empty() && item.front() == ' ') item.erase(item.begin());
        while (!item.empty() && item.back() == ' ') item.pop_back();
        if (!item.empty()) {
            EvaluatedStrategy e;
            e.label = item;
            if (item == "crossfade") {
                e.crossfade = true;
            } else {
                const Parsed<Strategy> s = parse_strategy(item);
                if (!s) throw Error(ErrorKind::Usage, "--strategies: " + s.error().message);
                e.strategy = *s;
                e.label = "{" + item + "}";
            }
            out.push_back(e);
        }
        if (semi == std::string::npos) break;
        start = semi + 1;
    }
    if (out.empty()) throw Error(ErrorKind::Usage, "--strategies: no strategy given");
    return out;
}

namespace {

// The cross-fade baseline of one interval: both keys' strokes warped to t,
// whole, against the target D* = (1 - t) D1(t) + t D2(t); frames in order
// (each stroke's flow is the warp's motion since the previous frame).
class Crossfade {
public:
    Crossfade(const IntervalWarp& reg, const std::vector<Stroke> keys[2], const std::string sources[2],
              const GridSpec& grid, const DensityParams& dp)
        : reg_(reg), keys_(keys), grid_(grid), dp_(dp) {
        const std::unique_ptr<FrameWarp> start = reg.warp->at(0.0);
        for (int s = 0; s < 2; ++s) {
            embedded_[s] = embed_key_strokes(reg, KeySide(s), keys[s], sources[s]);
            warp_embedded(*start, embedded_[s], previous_[s]);
        }
    }

    FrameSynthesis frame(double t) {
        FrameSynthesis f;
        f.t = t;
        DensityMap target(grid_);
        const std::unique_ptr<FrameWarp> at = reg_.warp->at(t);
        for (int s = 0; s < 2; ++s) {
            std::vector<std::vector<Vec2>> now;
            warp_embedded(*at, embedded_[s], now);
            DensityMap side(grid_);
            for (size_t k = 0; k < now.size(); ++k) {
                stamp_polyline(now[k], dp_, 1.0, side);
                Stroke stroke = keys_[s][k];
                stroke.points = now[k];
                std::vector<Vec2> flow(now[k].size());
                for (size_t p = 0; p < flow.size(); ++p) flow[p] = now[k][p] - previous_[s][k][p];
                f.strokes.push_back(std::move(stroke));
                f.refs.push_back({KeySide(s), int(k), int(k)});
                f.flow.push_back(std::move(flow));
            }
            const double w = s == 0 ? 1 - t : t;
            for (size_t c = 0; c < grid_.size(); ++c) target.value[c] += w * side.value[c];
            previous_[s] = std::move(now);
        }
        f.target_integral = target.integral();
        return f;
    }

private:
    const IntervalWarp& reg_;
    const std::vector<Stroke>* keys_;
    const GridSpec& grid_;
    const DensityParams& dp_;
    std::vector<Embedding> embedded_[2];
    std::vector<std::vector<Vec2>> previous_[2];
};

}  // namespace

std::vector<MetricsRow> crossfade_rows(const Scene& scene) {
    const GridSpec grid = density_grid(scene);
    const DensityParams& dp = scene.params.density;
    const IdentityWarp identity;
    std::vector<MetricsRow> rows;
    for (size_t l = 0; l < scene.layers.size(); ++l) {
        const LayerTrack& track = scene.layers[l];
        for (size_t i = 0; i < track.intervals.size(); ++i) {
            const IntervalSpec& spec = track.intervals[i];
            if (spec.hold) continue;
            const IntervalWarp reg = interval_warp(spec, identity);
            const std::vector<Stroke> key[2] = {prepare_key_strokes(track.keys[i].strokes, scene.max_segment),
                                                prepare_key_strokes(track.keys[i + 1].strokes, scene.max_segment)};
            const std::string sources[2] = {track.keys[i].source, track.keys[i + 1].source};
            Crossfade crossfade(reg, key, sources, grid, dp);
            const long f0 = track.keys[i].frame, f1 = track.keys[i + 1].frame;
            std::vector<FrameSynthesis> frames;
            for (long f = f0 + 1; f < f1; ++f)
                frames.push_back(crossfade.frame(spec.spacing(double(f - f0) / double(f1 - f0))));
            const IntervalMetrics m = measure_interval(key[0], key[1], frames, grid, dp);
            for (size_t k = 0; k < frames.size(); ++k) {
                MetricsRow r;
                r.frame = f0 + long(k) + 1;
                r.layer = int(l);
                r.layer_name = track.name;
                r.interval = int(i);
                r.t = frames[k].t;
                r.strokes = m.frames[k].strokes;
                r.length = m.frames[k].length;
                r.L_star = (1 - r.t) * total_length(key[0]) + r.t * total_length(key[1]);
                r.E_f = m.frames[k].E_f;
                r.E_p = m.frames[k].E_p;
                r.E_s = m.frames[k].E_s;
                r.E_m = m.frames[k].E_m;
                r.E_d = m.density_errors[k];
                rows.push_back(r);
            }
        }
    }
    std::sort(rows.begin(), rows.end(), [](const MetricsRow& a, const MetricsRow& b) {
        return a.frame != b.frame ? a.frame < b.frame : a.layer < b.layer;
    });
    return rows;
}

std::vector<PlotSeries> evaluate_strategies(const Scene& scene, const std::vector<EvaluatedStrategy>& strategies,
                                            const RunRequest& options) {
    std::vector<PlotSeries> runs;
    for (const EvaluatedStrategy& e : strategies) {
        PlotSeries s;
        s.label = e.label;
        if (e.crossfade) {
            s.rows = crossfade_rows(scene);
        } else {
            Scene copy = scene;
            copy.params.strategy = e.strategy;
            RunRequest o = options;
            o.metrics = true;
            for (const MetricsRow& r : metrics_rows(run_sequence(copy, o)))
                (r.key ? s.key_rows : s.rows).push_back(r);
        }
        runs.push_back(std::move(s));
    }
    return runs;
}

std::vector<MetricsRow> all_rows(const PlotSeries& s) {
    std::vector<MetricsRow> rows = s.rows;
    rows.insert(rows.end(), s.key_rows.begin(), s.key_rows.end());
    std::stable_sort(rows.begin(), rows.end(), [](const MetricsRow& a, const MetricsRow& b) {
        return a.frame != b.frame ? a.frame < b.frame : a.layer < b.layer;
    });
    return rows;
}

std::string summary_table(const std::vector<PlotSeries>& runs) {
    std::string o;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-18s %-7s %10s %10s %10s\n", "strategy", "", "mean", "median", "p95");
    o += buf;
    // The paper's metrics over the inbetweens; E_p into the keys over the key
    // rows; the fidelity diagnostics as errors: 1 - key coverage, and the
    // median stroke length's relative distance to the keys' interpolated median;
    // the ink diagnostics as they are (rows that have them).
    const char* names[] = {"E_f", "E_p", "E_s", "E_m", "E_d", "E_p key", "uncover", "length", "ink", "loose"};
    for (const PlotSeries& r : runs) {
        for (int m = 0; m < 10; ++m) {
            std::vector<double> v;
            for (const MetricsRow& row : m == 5 ? r.key_rows : r.rows) {
                if (m >= 8 && !row.has_ink) continue;
                const double ratio = row.key_median_length > 0 ? row.median_length / row.key_median_length - 1 : 0;
                const double x[] = {row.E_f, row.E_p, row.E_s, row.E_m, row.E_d, row.E_p, 1 - row.key_coverage,
                                    std::fabs(ratio), row.ink_ratio, row.looseness};
                v.push_back(x[m]);
            }
            if (v.empty()) continue;
            const Summary s = summarize(v);
            std::snprintf(buf, sizeof buf, "%-18s %-7s %10.4f %10.4f %10.4f\n", m == 0 ? r.label.c_str() : "", names[m],
                          s.mean, s.median, s.p95);
            o += buf;
        }
    }
    return o;
}

}  // namespace ib
