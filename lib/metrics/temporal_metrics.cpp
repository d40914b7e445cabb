#include "metrics/temporal_metrics.h"

#include <cmath>

#include "geom/bucket_grid.h"

namespace ib {

namespace {

double total(const std::vector<TrackedStroke>& s) {
    double L = 0;
    for (const TrackedStroke& x : s) L += x.length;
    return L;
}

}  // namespace

namespace {

// back[t][i]: match of stroke i of frame t in frame t-1 (-1: appears at t);
// fwd[t][i]: its match in frame t+1 (-1: disappears after t).
struct Matches {
    std::vector<std::vector<int>> back, fwd;
};

Matches match_frames(const std::vector<MetricsFrame>& frames) {
    const size_t n = frames.size();
    Matches m;
    m.back.resize(n);
    m.fwd.resize(n);
    for (size_t t = 0; t < n; ++t) {
        m.back[t].assign(frames[t].strokes.size(), -1);
        m.fwd[t].assign(frames[t].strokes.size(), -1);
    }
    for (size_t t = 1; t < n; ++t) {
        m.back[t] = match_strokes(frames[t].strokes, frames[t - 1].strokes);
        for (size_t i = 0; i < m.back[t].size(); ++i)
            if (m.back[t][i] >= 0) m.fwd[t - 1][size_t(m.back[t][i])] = int(i);
    }
    return m;
}

// Flickers (Sec. 4.1): a stroke appearing at t close (Eq. 5 < L/5) to a
// stroke of the same key stroke that disappeared after t-k, k in {2, 3}.
// Both ends of a flicker are excluded from popping.
struct Flickers {
    std::vector<std::vector<char>> appeared, disappeared;
};

Flickers find_flickers(const std::vector<MetricsFrame>& frames, const Matches& m, const MetricsParams& params) {
    const size_t n = frames.size();
    Flickers f;
    f.appeared.resize(n);
    f.disappeared.resize(n);
    for (size_t t = 0; t < n; ++t) {
        f.appeared[t].assign(frames[t].strokes.size(), 0);
        f.disappeared[t].assign(frames[t].strokes.size(), 0);
    }
    auto earlier_match = [&](size_t t, const TrackedStroke& s, size_t& u_out, size_t& j_out) {
        for (size_t k : {size_t(2), size_t(3)}) {
            if (k > t) return false;
            const size_t u = t - k;
            for (size_t j = 0; j < frames[u].strokes.size(); ++j) {
                const TrackedStroke& o = frames[u].strokes[j];
                if (m.fwd[u][j] >= 0 || o.side != s.side || o.key_stroke != s.key_stroke ||
                    o.points.size() != s.points.size())
                    continue;
                if (stroke_distance(o, s) < params.flicker_distance * s.length) {
                    u_out = u;
                    j_out = j;
                    return true;
                }
            }
        }
        return false;
    };
    for (size_t t = 2; t < n; ++t)
        for (size_t i = 0; i < frames[t].strokes.size(); ++i) {
            size_t u = 0, j = 0;
            if (m.back[t][i] < 0 && earlier_match(t, frames[t].strokes[i], u, j)) {
                f.appeared[t][i] = 1;
                f.disappeared[u][j] = 1;
            }
        }
    return f;
}

// E_p (Eq. 7), unnormalized: appearing at t, and disappearing at t (present
// at t-1, not at t), flickers excepted.
double popping(const std::vector<MetricsFrame>& frames, const Matches& m, const Flickers& f, size_t t) {
    if (t == 0) return 0;
    double E = 0;
    const std::vector<TrackedStroke>& S = frames[t].strokes;
    for (size_t i = 0; i < S.size(); ++i)
        if (m.back[t][i] < 0 && !f.appeared[t][i]) E += S[i].length;
    for (size_t j = 0; j < frames[t - 1].strokes.size(); ++j)
        if (m.fwd[t - 1][j] < 0 && !f.disappeared[t - 1][j]) E += frames[t - 1].strokes[j].length;
    return E;
}

// E_s (Eq. 8-9), unnormalized: strokes present at t-1, t, t+1.
double smoothness(const std::vector<MetricsFrame>& frames, const Matches& m, size_t t) {
    if (t == 0 || t + 1 >= frames.size()) return 0;
    double E = 0;
    const std::vector<TrackedStroke>& S = frames[t].strokes;
    for (size_t i = 0; i < S.size(); ++i) {
        if (m.back[t][i] < 0 || m.fwd[t][i] < 0 || S[i].points.empty()) continue;
        const TrackedStroke& a = frames[t - 1].strokes[size_t(m.back[t][i])];
        const TrackedStroke& c = frames[t + 1].strokes[size_t(m.fwd[t][i])];
        double sum = 0;
        for (size_t p = 0; p < S[i].points.size(); ++p) {
            const Vec2 x = S[i].points[p], xa = a.points[p], xc = c.points[p];
            const double delta = std::sqrt(0.5 * (glm::dot(x - xa, x - xa) + glm::dot(x - xc, x - xc)));
            // A point that does not move is perfectly smooth (docs/metrics.md).
            sum += delta > 0 ? 1.0 - glm::distance(x, 0.5 * (xa + xc)) / delta : 1.0;
        }
        E += S[i].length * sum / double(S[i].points.size());
    }
    return E;
}

// E_m (Eq. 10-11), unnormalized: strokes matched at t-1, against the
// reference flow, motion vectors averaged over points within ℓ.
double motion_incoherence(const std::vector<MetricsFrame>& frames, const Matches& m, size_t t, double l) {
    if (t == 0) return 0;
    const std::vector<TrackedStroke>& S = frames[t].strokes;
    struct P {
        Vec2 x, v;
    };
    std::vector<P> pts;
    BucketGrid grid(l);
    for (size_t i = 0; i < S.size(); ++i) {
        if (m.back[t][i] < 0) continue;
        const TrackedStroke& a = frames[t - 1].strokes[size_t(m.back[t][i])];
        for (size_t p = 0; p < S[i].points.size(); ++p) {
            const Vec2 x = S[i].points[p];
            grid.insert(x, uint32_t(pts.size()));
            pts.push_back({x, x - a.points[p]});
        }
    }
    auto mean_motion_near = [&](const Vec2& x) {
        Vec2 avg(0, 0);
        size_t count = 0;
        grid.for_each_within(grid.bucket_of(x), 1, [&](const std::vector<uint32_t>& ids) {
            for (uint32_t q : ids)
                if (glm::distance(pts[q].x, x) < l) {
                    avg += pts[q].v;
                    ++count;
                }
        });
        return avg / double(count);  // count >= 1: the point itself
    };
    double E = 0;
    size_t base = 0;
    for (size_t i = 0; i < S.size(); ++i) {
        if (m.back[t][i] < 0) continue;
        double sum = 0;
        for (size_t p = 0; p < S[i].points.size(); ++p) {
            const Vec2 ref = p < S[i].flow.size() ? S[i].flow[p] : Vec2(0, 0);
            sum += glm::distance(ref, mean_motion_near(pts[base + p].x));
        }
        if (!S[i].points.empty()) E += S[i].length * sum / double(S[i].points.size());
        base += S[i].points.size();
    }
    return E;
}

}  // namespace

std::vector<FrameMetrics> temporal_metrics(const std::vector<MetricsFrame>& frames, const MetricsParams& params) {
    const Matches matches = match_frames(frames);
    const Flickers flickers = find_flickers(frames, matches, params);
    std::vector<FrameMetrics> out;
    for (size_t t = 0; t < frames.size(); ++t) {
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
            if (flickers.appeared[t][i]) m.E_f += S[i].length;
        m.E_p = popping(frames, matches, flickers, t);
        m.E_s = smoothness(frames, matches, t);
        m.E_m = motion_incoherence(frames, matches, t, params.neighbourhood);
        m.E_f /= m.length;
        m.E_p /= m.length;
        m.E_s /= m.length;
        m.E_m /= m.length;
        out.push_back(m);
    }
    return out;
}

}  // namespace ib
