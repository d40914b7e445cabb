#include "metrics/temporal_metrics.h"

#include <cmath>
#include <map>

namespace ib {

namespace {

double total(const std::vector<TrackedStroke>& s) {
    double L = 0;
    for (const TrackedStroke& x : s) L += x.length;
    return L;
}

}  // namespace

std::vector<FrameMetrics> temporal_metrics(const std::vector<MetricsFrame>& frames, const MetricsParams& params) {
    const size_t n = frames.size();
    // back[t][i]: match of stroke i of frame t in frame t-1 (-1: appears at t);
    // fwd[t][i]: its match in frame t+1 (-1: disappears after t).
    std::vector<std::vector<int>> back(n), fwd(n);
    for (size_t t = 0; t < n; ++t) {
        back[t].assign(frames[t].strokes.size(), -1);
        fwd[t].assign(frames[t].strokes.size(), -1);
    }
    for (size_t t = 1; t < n; ++t) {
        const std::vector<int> m = match_strokes(frames[t].strokes, frames[t - 1].strokes);
        back[t] = m;
        for (size_t i = 0; i < m.size(); ++i)
            if (m[i] >= 0) fwd[t - 1][size_t(m[i])] = int(i);
    }

    // Flickers (Sec. 4.1): a stroke appearing at t close (Eq. 5 < L/5) to a
    // stroke of the same key stroke that disappeared after t-k, k in {2, 3}.
    // Both ends of a flicker are excluded from popping.
    std::vector<std::vector<char>> flicker(n), disappeared_into_flicker(n);
    for (size_t t = 0; t < n; ++t) {
        flicker[t].assign(frames[t].strokes.size(), 0);
        disappeared_into_flicker[t].assign(frames[t].strokes.size(), 0);
    }
    for (size_t t = 2; t < n; ++t)
        for (size_t i = 0; i < frames[t].strokes.size(); ++i) {
            if (back[t][i] >= 0) continue;
            const TrackedStroke& s = frames[t].strokes[i];
            for (size_t k : {size_t(2), size_t(3)}) {
                if (k > t) break;
                const size_t u = t - k;
                bool found = false;
                for (size_t j = 0; j < frames[u].strokes.size(); ++j) {
                    const TrackedStroke& o = frames[u].strokes[j];
                    if (fwd[u][j] >= 0 || o.side != s.side || o.key_stroke != s.key_stroke ||
                        o.points.size() != s.points.size())
                        continue;
                    if (stroke_distance(o, s) < params.flicker_distance * s.length) {
                        flicker[t][i] = 1;
                        disappeared_into_flicker[u][j] = 1;
                        found = true;
                        break;
                    }
                }
                if (found) break;
            }
        }

    std::vector<FrameMetrics> out;
    for (size_t t = 0; t < n; ++t) {
        if (!frames[t].measured) continue;
        const std::vector<TrackedStroke>& S = frames[t].strokes;
        FrameMetrics m;
        m.strokes = S.size();
        m.length = total(S);
        if (!(m.length > 0)) {
            out.push_back(m);
            continue;
        }
        // E_f (Eq. 6), with |Ŝ| read as the stroke's length.
        for (size_t i = 0; i < S.size(); ++i)
            if (flicker[t][i]) m.E_f += S[i].length;
        // E_p (Eq. 7): appearing at t, and disappearing at t (present at t-1, not at t).
        for (size_t i = 0; i < S.size(); ++i)
            if (t > 0 && back[t][i] < 0 && !flicker[t][i]) m.E_p += S[i].length;
        if (t > 0)
            for (size_t j = 0; j < frames[t - 1].strokes.size(); ++j)
                if (fwd[t - 1][j] < 0 && !disappeared_into_flicker[t - 1][j]) m.E_p += frames[t - 1].strokes[j].length;
        // E_s (Eq. 8-9): strokes present at t-1, t, t+1.
        if (t > 0 && t + 1 < n)
            for (size_t i = 0; i < S.size(); ++i) {
                if (back[t][i] < 0 || fwd[t][i] < 0) continue;
                const TrackedStroke& a = frames[t - 1].strokes[size_t(back[t][i])];
                const TrackedStroke& c = frames[t + 1].strokes[size_t(fwd[t][i])];
                double sum = 0;
                for (size_t p = 0; p < S[i].points.size(); ++p) {
                    const Vec2 x = S[i].points[p], xa = a.points[p], xc = c.points[p];
                    const double delta = std::sqrt(0.5 * (glm::dot(x - xa, x - xa) + glm::dot(x - xc, x - xc)));
                    // A point that does not move is perfectly smooth (docs/metrics.md).
                    sum += delta > 0 ? 1.0 - glm::distance(x, 0.5 * (xa + xc)) / delta : 1.0;
                }
                if (!S[i].points.empty()) m.E_s += S[i].length * sum / double(S[i].points.size());
            }
        // E_m (Eq. 10-11): strokes matched at t-1, against the reference flow,
        // motion vectors averaged over points within ℓ.
        if (t > 0) {
            struct P {
                Vec2 x, v;
            };
            std::vector<P> pts;
            std::map<std::pair<long, long>, std::vector<size_t>> grid;
            const double l = params.neighbourhood;
            for (size_t i = 0; i < S.size(); ++i) {
                if (back[t][i] < 0) continue;
                const TrackedStroke& a = frames[t - 1].strokes[size_t(back[t][i])];
                for (size_t p = 0; p < S[i].points.size(); ++p) {
                    const Vec2 x = S[i].points[p];
                    grid[{long(std::floor(x.x / l)), long(std::floor(x.y / l))}].push_back(pts.size());
                    pts.push_back({x, x - a.points[p]});
                }
            }
            size_t base = 0;
            for (size_t i = 0; i < S.size(); ++i) {
                if (back[t][i] < 0) continue;
                double sum = 0;
                for (size_t p = 0; p < S[i].points.size(); ++p) {
                    const Vec2 x = pts[base + p].x;
                    Vec2 avg(0, 0);
                    size_t count = 0;
                    const long cx = long(std::floor(x.x / l)), cy = long(std::floor(x.y / l));
                    for (long gy = cy - 1; gy <= cy + 1; ++gy)
                        for (long gx = cx - 1; gx <= cx + 1; ++gx) {
                            auto it = grid.find({gx, gy});
                            if (it == grid.end()) continue;
                            for (size_t q : it->second)
                                if (glm::distance(pts[q].x, x) < l) {
                                    avg += pts[q].v;
                                    ++count;
                                }
                        }
                    avg /= double(count);  // count >= 1: the point itself
                    const Vec2 ref = p < S[i].flow.size() ? S[i].flow[p] : Vec2(0, 0);
                    sum += glm::distance(ref, avg);
                }
                if (!S[i].points.empty()) m.E_m += S[i].length * sum / double(S[i].points.size());
                base += S[i].points.size();
            }
        }
        m.E_f /= m.length;
        m.E_p /= m.length;
        m.E_s /= m.length;
        m.E_m /= m.length;
        out.push_back(m);
    }
    return out;
}

}  // namespace ib
