#include "warp/registration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <nanoflann.hpp>

#include "core/job_pool.h"
#include "geom/affine.h"
#include "geom/bucket_grid.h"
#include "geom/resample.h"

namespace ib {

namespace {

// Nearest-neighbour queries over a fixed point set (nanoflann k-d tree).
class PointIndex {
public:
    explicit PointIndex(const std::vector<Vec2>& points) : cloud_{points}, tree_(2, cloud_) {}
    // Index of the point nearest to p, and its squared distance.
    size_t nearest(const Vec2& p, double& d2) const {
        const double q[2] = {p.x, p.y};
        size_t index = 0;
        d2 = 0;
        tree_.knnSearch(q, 1, &index, &d2);
        return index;
    }

private:
    struct Cloud {
        const std::vector<Vec2>& points;
        size_t kdtree_get_point_count() const { return points.size(); }
        double kdtree_get_pt(size_t i, size_t dim) const { return dim == 0 ? points[i].x : points[i].y; }
        template <class Box>
        bool kdtree_get_bbox(Box&) const {
            return false;
        }
    };
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2, size_t>;
    Cloud cloud_;
    Tree tree_;
};

// The drawing's ink as a point set: stroke points every `step` px, one per
// `step`-sized cell, so that where rough strokes overlap the shape does not
// weigh more (the fit matches shapes, not amounts of ink); with each point,
// the unit normal of its stroke there (0 for a lone dot).
struct Ink {
    std::vector<Vec2> points, normals;
};

Ink sample_ink(const std::vector<Stroke>& strokes, double step) {
    Ink out;
    BucketGrid occupied(step);  // the cells that hold a point
    auto add = [&](const Vec2& p, const Vec2& tangent) {
        const Bucket c = occupied.bucket_of(p);
        if (occupied.at(c)) return;
        occupied.insert(c, uint32_t(out.points.size()));
        const double len = glm::length(tangent);
        out.points.push_back(p);
        out.normals.push_back(len > 0 ? Vec2(-tangent.y, tangent.x) / len : Vec2(0, 0));
    };
    std::vector<WeightedPoint> samples;
    for (const Stroke& s : strokes) {
        if (s.points.size() == 1) add(s.points[0], Vec2(0, 0));
        samples.clear();
        resample_weighted(s.points, step, samples);
        for (size_t k = 0; k < samples.size(); ++k) {
            const size_t prev = k == 0 ? 0 : k - 1, next = std::min(samples.size() - 1, k + 1);
            add(samples[k].p, samples[next].p - samples[prev].p);
        }
    }
    return out;
}

std::vector<Vec2> sample_points(const std::vector<Stroke>& strokes, double step) {
    return sample_ink(strokes, step).points;
}

struct Pair {
    size_t source;  // index into the key-1 points
    Vec2 target;    // a key-2 point
    double d2;      // squared distance now
    size_t target_index;  // of `target` in the key-2 points
};

// Each query's nearest point of `index` and its squared distance, the
// queries split in fixed blocks over `threads` (the answers do not depend
// on the split: each query is answered alone).
struct Nearest {
    size_t index;
    double d2;
};
constexpr size_t kQueryBlock = 512;
std::vector<Nearest> nearest_all(const PointIndex& index, const std::vector<Vec2>& queries, int threads) {
    std::vector<Nearest> out(queries.size());
    const auto answer = [&](size_t from, size_t to) {
        for (size_t i = from; i < to; ++i) out[i].index = index.nearest(queries[i], out[i].d2);
    };
    const size_t blocks = (queries.size() + kQueryBlock - 1) / kQueryBlock;
    if (threads <= 1 || blocks <= 1) {  // the global alignment's passes, and one-thread runs: no pool
        answer(0, queries.size());
        return out;
    }
    run_jobs(blocks, threads, [&](size_t b) { answer(b * kQueryBlock, std::min(queries.size(), (b + 1) * kQueryBlock)); });
    return out;
}

// Closest points both ways: each key-1 point (at `moved`) to its nearest key-2
// point, each key-2 point to its nearest moved key-1 point; pairs further than
// `trim` times the median distance are outliers and dropped.
std::vector<Pair> correspondences(const std::vector<Vec2>& moved, const std::vector<Vec2>& Q, const PointIndex& q_index,
                                  double trim, double floor, int threads = 1) {
    std::vector<Pair> pairs;
    pairs.reserve(moved.size() + Q.size());
    const PointIndex m_index(moved);
    const std::vector<Nearest> to_q = nearest_all(q_index, moved, threads), to_moved = nearest_all(m_index, Q, threads);
    for (size_t i = 0; i < moved.size(); ++i) pairs.push_back({i, Q[to_q[i].index], to_q[i].d2, to_q[i].index});
    for (size_t j = 0; j < Q.size(); ++j) pairs.push_back({to_moved[j].index, Q[j], to_moved[j].d2, j});
    std::vector<double> d2s;
    for (const Pair& p : pairs) d2s.push_back(p.d2);
    std::nth_element(d2s.begin(), d2s.begin() + long(d2s.size() / 2), d2s.end());
    const double limit = std::max(trim * std::sqrt(d2s[d2s.size() / 2]), floor);
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(), [&](const Pair& p) { return p.d2 > limit * limit; }),
                pairs.end());
    return pairs;
}

// Least-squares M, t with M s + t ~ d over the pairs: a similarity
// (rotation, uniform scale) or a general affine map.
Affine fit_affine(const std::vector<Vec2>& P, const std::vector<Pair>& pairs, bool similarity) {
    Affine a;
    if (pairs.size() < 3) return a;
    Vec2 sc(0, 0), dc(0, 0);
    for (const Pair& p : pairs) {
        sc += P[p.source];
        dc += p.target;
    }
    sc /= double(pairs.size());
    dc /= double(pairs.size());
    double sxx = 0, sxy = 0, syy = 0, dxsx = 0, dxsy = 0, dysx = 0, dysy = 0;
    for (const Pair& p : pairs) {
        const Vec2 s = P[p.source] - sc, d = p.target - dc;
        sxx += s.x * s.x;
        sxy += s.x * s.y;
        syy += s.y * s.y;
        dxsx += d.x * s.x;
        dxsy += d.x * s.y;
        dysx += d.y * s.x;
        dysy += d.y * s.y;
    }
    const double det = sxx * syy - sxy * sxy;
    if (similarity || !(std::fabs(det) > 1e-9 * (sxx + syy) * (sxx + syy))) {
        const double norm = sxx + syy;
        if (!(norm > 0)) return a;
        const double c = (dxsx + dysy) / norm, s = (dysx - dxsy) / norm;
        a = Affine::from_rows(c, -s, s, c, {0, 0});
    } else {
        // M = [d s^T] [s s^T]^-1.
        a = Affine::from_rows((dxsx * syy - dxsy * sxy) / det, (dxsy * sxx - dxsx * sxy) / det,
                              (dysx * syy - dysy * sxy) / det, (dysy * sxx - dysx * sxy) / det, {0, 0});
    }
    const Vec2 t = dc - a.linear(sc);
    a.e = t.x;
    a.f = t.y;
    return a;
}

double mean_distance(const std::vector<Pair>& pairs) {
    double sum = 0;
    for (const Pair& p : pairs) sum += std::sqrt(p.d2);
    return pairs.empty() ? 0 : sum / double(pairs.size());
}

// How far two maps are apart: the largest change of a matrix entry, or of
// the translation in units of 1000 px (so 1e-4 is 0.1 px at 1000 px).
double max_change(const Affine& a, const Affine& b) {
    double d = std::max(std::fabs(a.e - b.e), std::fabs(a.f - b.f)) / 1000;
    for (double m : {a.a - b.a, a.b - b.b, a.c - b.c, a.d - b.d}) d = std::max(d, std::fabs(m));
    return d;
}

// Mean and covariance of a point set.
struct Moments {
    Vec2 mean{0, 0};
    double xx = 0, xy = 0, yy = 0;
};

Moments moments(const std::vector<Vec2>& pts) {
    Moments m;
    for (const Vec2& p : pts) m.mean += p;
    m.mean /= double(pts.size());
    for (const Vec2& p : pts) {
        const Vec2 d = p - m.mean;
        m.xx += d.x * d.x;
        m.xy += d.x * d.y;
        m.yy += d.y * d.y;
    }
    m.xx /= double(pts.size());
    m.xy /= double(pts.size());
    m.yy /= double(pts.size());
    return m;
}

// The symmetric square root (power +1/2 or -1/2) of a 2x2 covariance, its
// eigenvalues kept above 1e-9 (a degenerate, collinear set stays invertible).
void covariance_power(const Moments& m, double power, double out[4]) {
    Eigen::Matrix2d c;
    c << m.xx, m.xy, m.xy, m.yy;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen;
    eigen.computeDirect(c);
    const Eigen::Vector2d p = eigen.eigenvalues().cwiseMax(1e-9).array().pow(power).matrix();
    const Eigen::Matrix2d root = eigen.eigenvectors() * p.asDiagonal() * eigen.eigenvectors().transpose();
    out[0] = root(0, 0);
    out[1] = root(0, 1);
    out[2] = root(1, 0);
    out[3] = root(1, 1);
}

// Mean distance a point of P moves under a.
double mean_motion(const Affine& a, const std::vector<Vec2>& P) {
    double sum = 0;
    for (const Vec2& p : P) sum += glm::length(a(p) - p);
    return P.empty() ? 0 : sum / double(P.size());
}

// Mean distance between where two maps put the points of P.
double mean_difference(const Affine& a, const Affine& b, const std::vector<Vec2>& P) {
    double sum = 0;
    for (const Vec2& p : P) sum += glm::length(a(p) - b(p));
    return P.empty() ? 0 : sum / double(P.size());
}

// The fit an animator means. Fits that put the drawing in about the same
// place (within 5% of its size) are one solution, represented by its
// smallest residual; of the solutions that fit about equally well (within
// 10% or 0.25 px of the best residual), the one that moves the drawing least
// wins. A straight or symmetric drawing fits itself turned by 180° or
// mirrored as well as in place; the smallest residual alone would pick
// either, and the inbetweens would spin (docs/method.md, "Automatic
// registration").
Affine least_motion_fit(std::vector<std::pair<Affine, double>> fits, const std::vector<Vec2>& P) {
    std::stable_sort(fits.begin(), fits.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    Vec2 lo = P.empty() ? Vec2(0, 0) : P[0], hi = lo;
    for (const Vec2& p : P) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double same_place = 0.05 * glm::length(hi - lo);
    std::vector<std::pair<Affine, double>> solutions;
    for (const auto& f : fits) {
        bool known = false;
        for (const auto& s : solutions) known = known || mean_difference(f.first, s.first, P) < same_place;
        if (!known) solutions.push_back(f);
    }
    const double best = solutions.empty() ? 0 : solutions.front().second;
    const double tolerance = std::max(0.25, 0.1 * best);
    Affine chosen = solutions.empty() ? Affine{} : solutions.front().first;
    double least = std::numeric_limits<double>::infinity();
    for (const auto& [map, score] : solutions) {
        if (!(score <= best + tolerance)) continue;
        const double motion = mean_motion(map, P);
        if (motion < least) {
            least = motion;
            chosen = map;
        }
    }
    return chosen;
}

// Stage 1: affine ICP from several starts. A start matches the two point
// sets' means and covariances, M = C_Q^1/2 R(θ) C_P^-1/2, for rotations θ
// around the circle (rough keys have no stroke to pair, a turned drawing no
// preferred angle, and a stretched one no common scale); each is refined as
// a similarity and as general affine maps; of the fits with about the
// smallest symmetric residual, the one with the least motion wins.
Affine global_alignment(const std::vector<Vec2>& P, const std::vector<Vec2>& Q, const PointIndex& q_index,
                        const RegistrationParams& params) {
    const Moments mp = moments(P), mq = moments(Q);
    double wp[4], sq[4];
    covariance_power(mp, -0.5, wp);
    covariance_power(mq, 0.5, sq);
    auto run = [&](Affine a, bool similarity, double& score) {
        std::vector<Vec2> moved(P.size());
        for (int it = 0; it < params.global_iterations; ++it) {
            for (size_t i = 0; i < P.size(); ++i) moved[i] = a(P[i]);
            const std::vector<Pair> pairs = correspondences(moved, Q, q_index, 2.5, params.sample_step);
            const Affine next = fit_affine(P, pairs, similarity);
            const bool converged = max_change(a, next) < 1e-4;
            a = next;
            if (converged) break;
        }
        for (size_t i = 0; i < P.size(); ++i) moved[i] = a(P[i]);
        score = mean_distance(correspondences(moved, Q, q_index, 1e9, 0));
        return a;
    };
    // Each start on its own (on the threads), its three fits kept in start order.
    const int starts = std::max(1, params.start_angles);
    std::vector<std::array<std::pair<Affine, double>, 3>> by_start(static_cast<size_t>(starts));
    run_jobs(size_t(starts), params.threads, [&](size_t job) {
        const int k = int(job);
        const double angle = 2 * M_PI * k / starts, c = std::cos(angle), s = std::sin(angle);
        // M = sq R wp.
        const double r[4] = {c * wp[0] - s * wp[2], c * wp[1] - s * wp[3], s * wp[0] + c * wp[2], s * wp[1] + c * wp[3]};
        Affine a = Affine::from_rows(sq[0] * r[0] + sq[1] * r[2], sq[0] * r[1] + sq[1] * r[3],
                                     sq[2] * r[0] + sq[3] * r[2], sq[2] * r[1] + sq[3] * r[3], {0, 0});
        const Vec2 t = mq.mean - a.linear(mp.mean);
        a.e = t.x;
        a.f = t.y;
        // A similarity (few degrees of freedom, little sliding along the
        // strokes), the general affine map refined from it, and the general
        // map refined from the moment-matched start itself (for a stretched
        // drawing that start is next to the right map, which refining from
        // the similarity slides away from along the strokes).
        double similar = 0, general = 0, matched = 0;
        const Affine as = run(a, true, similar);
        const Affine ag = run(as, false, general);
        const Affine am = run(a, false, matched);
        by_start[job] = {{{as, similar}, {ag, general}, {am, matched}}};
    });
    std::vector<std::pair<Affine, double>> fits;  // (map, symmetric residual)
    for (const auto& three : by_start) fits.insert(fits.end(), three.begin(), three.end());
    return least_motion_fit(fits, P);
}

// Stage 1 on the ink sampled at twice the step.
Affine coarse_alignment(const std::vector<Stroke>& key1, const std::vector<Stroke>& key2, const RegistrationParams& params) {
    RegistrationParams coarse = params;
    coarse.sample_step = 2 * params.sample_step;
    const std::vector<Vec2> P = sample_points(key1, coarse.sample_step), Q = sample_points(key2, coarse.sample_step);
    return global_alignment(P, Q, PointIndex(Q), coarse);
}

// The lattice's edges and quad diagonals (diagonals resist shear).
std::vector<std::pair<int, int>> lattice_edges(const Lattice& l) {
    std::set<std::pair<int, int>> edges;
    for (const Quad& q : l.quads)
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b) edges.insert({std::min(q[size_t(a)], q[size_t(b)]), std::max(q[size_t(a)], q[size_t(b)])});
    return {edges.begin(), edges.end()};
}

// Bilinear weights of a quad's four corners at c.
void corner_weights(const LatticeCoords& c, double w[4]) {
    w[0] = (1 - c.u) * (1 - c.v);
    w[1] = c.u * (1 - c.v);
    w[2] = c.u * c.v;
    w[3] = (1 - c.u) * c.v;
}

// ARAP's local step: each vertex's best rotation (an angle) from its edges,
// rest shape `aligned`, current shape l.second.
void local_rotations(const Lattice& l, const std::vector<Vec2>& aligned, const std::vector<std::pair<int, int>>& edges,
                     std::vector<double>& angle) {
    const size_t nv = l.second.size();
    std::vector<double> s00(nv, 0), s01(nv, 0), s10(nv, 0), s11(nv, 0);
    for (const auto& [i, j] : edges) {
        const Vec2 e0 = aligned[size_t(i)] - aligned[size_t(j)], e = l.second[size_t(i)] - l.second[size_t(j)];
        for (int v : {i, j}) {
            s00[size_t(v)] += e.x * e0.x;
            s01[size_t(v)] += e.x * e0.y;
            s10[size_t(v)] += e.y * e0.x;
            s11[size_t(v)] += e.y * e0.y;
        }
    }
    angle.resize(nv);
    for (size_t v = 0; v < nv; ++v) angle[v] = std::atan2(s10[v] - s01[v], s00[v] + s11[v]);
}

// ARAP's R_ij (A_i - A_j): edge (i, j) of the rest shape turned by the mean
// of its vertices' rotations.
Vec2 rotated_rest_edge(const std::vector<Vec2>& aligned, const std::vector<double>& angle, int i, int j) {
    const double ang = 0.5 * (angle[size_t(i)] + angle[size_t(j)]);
    const Vec2 e0 = aligned[size_t(i)] - aligned[size_t(j)];
    return Vec2(std::cos(ang) * e0.x - std::sin(ang) * e0.y, std::sin(ang) * e0.x + std::cos(ang) * e0.y);
}

// The lattice solve's normal equations in the unknowns (x_0, y_0, x_1, ...),
// kept from iteration to iteration: its buffers, and the factorization's
// ordering (every quad contributes a block, zero where no pair falls, so the
// sparsity pattern never changes and is analysed once).
class LatticeSystem {
public:
    explicit LatticeSystem(const Lattice& l) : l_(l), blocks_(l.quads.size()), used_(l.quads.size(), 0) {}

    void clear() {
        entries_.clear();
        b_ = Eigen::VectorXd::Zero(long(2 * l_.second.size()));
    }

    // The data term: a pair's residual r = B_p V - q weighs r^T M r,
    // M = (1 - α) I + α n n^T, n key 2's normal at q (α = point_to_line): the
    // ink pins a point across its stroke, less along it. Pairs are summed per
    // quad (an 8 x 8 block over its corners' x and y) before they become
    // matrix entries: ten or so pairs share a quad.
    void add_pairs(const std::vector<Pair>& pairs, const std::vector<LatticeCoords>& at,
                   const std::vector<Vec2>& q_normals, double alpha) {
        for (const Pair& p : pairs) {
            const LatticeCoords& c = at[p.source];
            if (c.quad < 0) continue;
            const Vec2 n = q_normals[p.target_index];
            const bool line = n.x != 0 || n.y != 0;  // a lone dot has no direction
            const double a = line ? alpha : 0.0;
            const double m[2][2] = {{1 - a + a * n.x * n.x, a * n.x * n.y}, {a * n.x * n.y, 1 - a + a * n.y * n.y}};
            const double mq[2] = {m[0][0] * p.target.x + m[0][1] * p.target.y, m[1][0] * p.target.x + m[1][1] * p.target.y};
            double wc[4];
            corner_weights(c, wc);
            const size_t quad = size_t(c.quad);
            if (!used_[quad]) blocks_[quad].fill(0.0);
            used_[quad] = 1;
            std::array<double, 64>& block = blocks_[quad];
            const Quad& q = l_.quads[quad];
            for (int i = 0; i < 4; ++i) {
                for (int j = 0; j < 4; ++j)
                    for (int r = 0; r < 2; ++r)
                        for (int k = 0; k < 2; ++k) block[size_t((2 * i + r) * 8 + 2 * j + k)] += wc[i] * wc[j] * m[r][k];
                b_[2 * q[size_t(i)]] += wc[i] * mq[0];
                b_[2 * q[size_t(i)] + 1] += wc[i] * mq[1];
            }
        }
        for (size_t quad = 0; quad < l_.quads.size(); ++quad) {
            const Quad& q = l_.quads[quad];
            for (int row = 0; row < 8; ++row)
                for (int col = 0; col < 8; ++col)
                    entries_.emplace_back(2 * q[size_t(row / 2)] + row % 2, 2 * q[size_t(col / 2)] + col % 2,
                                          used_[quad] ? blocks_[quad][size_t(row * 8 + col)] : 0.0);
            used_[quad] = 0;
        }
    }

    // The rigidity term: w |(V_i - V_j) - R_ij (A_i - A_j)|^2 per edge, R_ij
    // the mean of its vertices' rotations; and a faint pull to the current
    // positions, which keeps parts without data where they are.
    void add_rigidity(const std::vector<std::pair<int, int>>& edges, const std::vector<double>& angle,
                      const std::vector<Vec2>& aligned, double w_all, const std::vector<double>* gain = nullptr) {
        for (size_t e = 0; e < edges.size(); ++e) {
            const auto& [i, j] = edges[e];
            const double w = gain ? w_all * (*gain)[e] : w_all;
            const Vec2 r = rotated_rest_edge(aligned, angle, i, j);
            for (int d = 0; d < 2; ++d) {
                entries_.emplace_back(2 * i + d, 2 * i + d, w);
                entries_.emplace_back(2 * j + d, 2 * j + d, w);
                entries_.emplace_back(2 * i + d, 2 * j + d, -w);
                entries_.emplace_back(2 * j + d, 2 * i + d, -w);
                b_[2 * i + d] += w * r[d];
                b_[2 * j + d] -= w * r[d];
            }
        }
        for (size_t v = 0; v < l_.second.size(); ++v)
            for (int d = 0; d < 2; ++d) {
                entries_.emplace_back(int(2 * v) + d, int(2 * v) + d, 1e-6 * w_all);
                b_[long(2 * v) + d] += 1e-6 * w_all * l_.second[v][d];
            }
    }

    // Solves for the vertices; false when the factorization fails.
    bool solve(std::vector<Vec2>& vertices) {
        const Eigen::Index n = Eigen::Index(2 * vertices.size());
        Eigen::SparseMatrix<double> A(n, n);
        A.setFromTriplets(entries_.begin(), entries_.end());
        if (!analysed_) solver_.analyzePattern(A);
        analysed_ = true;
        solver_.factorize(A);
        if (solver_.info() != Eigen::Success) return false;
        const Eigen::VectorXd x = solver_.solve(b_);
        for (size_t v = 0; v < vertices.size(); ++v)
            if (std::isfinite(x[long(2 * v)]) && std::isfinite(x[long(2 * v) + 1]))
                vertices[v] = Vec2(x[long(2 * v)], x[long(2 * v) + 1]);
        return true;
    }

private:
    const Lattice& l_;
    std::vector<std::array<double, 64>> blocks_;  // per quad, summed pairs
    std::vector<char> used_;                      // quads with a pair this iteration
    // Kept across iterations: their memory is allocated once (regrown
    // vectors of triplets were a third of the fit's time, in page faults).
    std::vector<Eigen::Triplet<double>> entries_;
    Eigen::VectorXd b_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
    bool analysed_ = false;
};

// What a fit brings together: key 1's ink P (the points that move) and key
// 2's ink, with its nearest-point index.
struct FitInk {
    const std::vector<Vec2>& P;
    const Ink& key2;
    const PointIndex& q_index;
};

// Stage 2: the lattice vertices V (second configuration) minimizing
// sum_pairs r^T M r + w sum_edges |(V_i - V_j) - R_ij (A_i - A_j)|^2,
// A the globally aligned lattice (so the affine part of the motion costs
// nothing), alternating closest points, local rotations and one sparse
// solve per iteration; w from rigid to flexible over the levels.
void fit_lattice(Lattice& l, const std::vector<Vec2>& aligned, double rigidity, const FitInk& ink,
                 const RegistrationParams& params, const std::vector<double>* edge_gain = nullptr) {
    const std::vector<Vec2>& P = ink.P;
    const Ink& key2 = ink.key2;
    const PointIndex& q_index = ink.q_index;
    const QuadLocator locate(l, l.first);
    std::vector<LatticeCoords> at(P.size());
    for (size_t i = 0; i < P.size(); ++i) at[i] = locate.nearest(P[i]);
    const std::vector<std::pair<int, int>> edges = lattice_edges(l);
    std::vector<double> angle;
    std::vector<Vec2> moved(P.size());
    LatticeSystem system(l);
    for (int it = 0; it < params.iterations_per_level; ++it) {
        for (size_t i = 0; i < P.size(); ++i)
            moved[i] = at[i].quad < 0 ? P[i] : bilinear(l.second, l.quads[size_t(at[i].quad)], at[i].u, at[i].v);
        const std::vector<Pair> pairs =
            correspondences(moved, key2.points, q_index, params.trim, params.trim_floor_cells * params.cell, params.threads);
        local_rotations(l, aligned, edges, angle);
        const double w = rigidity * double(std::max<size_t>(1, pairs.size())) / double(std::max<size_t>(1, edges.size()));
        system.clear();
        system.add_pairs(pairs, at, key2.normals, params.point_to_line);
        system.add_rigidity(edges, angle, aligned, w, edge_gain);
        if (!system.solve(l.second)) return;
    }
}

// Distances both ways: each moved key-1 point to the nearest key-2 point and
// each key-2 point to the nearest moved key-1 point (a fit that folds key 1
// onto part of key 2 leaves the rest of key 2 far away).
RegistrationFit residuals(const std::vector<Vec2>& moved, const std::vector<Vec2>& Q, const PointIndex& q_index,
                          int threads = 1) {
    RegistrationFit fit;
    if (moved.empty() || Q.empty()) return fit;
    std::vector<double> d;
    d.reserve(moved.size() + Q.size());
    for (const Nearest& n : nearest_all(q_index, moved, threads)) d.push_back(std::sqrt(n.d2));
    const PointIndex m_index(moved);
    for (const Nearest& n : nearest_all(m_index, Q, threads)) d.push_back(std::sqrt(n.d2));
    for (size_t i = 0; i < d.size(); ++i) (i < moved.size() ? fit.forward : fit.backward) += d[i];
    fit.mean = (fit.forward + fit.backward) / double(d.size());
    fit.forward /= double(moved.size());
    fit.backward /= double(Q.size());
    std::sort(d.begin(), d.end());
    fit.p95 = d[std::min(d.size() - 1, size_t(std::ceil(0.95 * double(d.size()))) - 1)];
    return fit;
}

// Key-1 points carried by the lattice (first configuration -> second).
std::vector<Vec2> warp_points(const Lattice& l, const std::vector<Vec2>& P) {
    const QuadLocator locate(l, l.first);
    std::vector<Vec2> moved(P.size());
    for (size_t i = 0; i < P.size(); ++i) {
        const LatticeCoords c = locate.nearest(P[i]);
        moved[i] = c.quad < 0 ? P[i] : bilinear(l.second, l.quads[size_t(c.quad)], c.u, c.v);
    }
    return moved;
}

// Whether quad q is folded in configuration P (the lattice reader's test).
bool is_folded(const Lattice& l, const std::vector<Vec2>& P, const Quad& q) { return quad_is_folded(P, q, l.cell); }

size_t folded_count(const Lattice& l) { return second_key_folds(l).size(); }

// The quads that hold ink: 1 where key 1's points lie (first
// configuration), 2 where only key 2's do (second configuration: where a
// quad is folded, only roughly).
std::vector<char> inked_quads(const Lattice& l, const std::vector<Vec2>& P, const std::vector<Vec2>& Q) {
    std::vector<char> inked(l.quads.size(), 0);
    const QuadLocator first(l, l.first), second(l, l.second);
    for (const Vec2& p : Q)
        if (const int q = second.locate(p).quad; q >= 0) inked[size_t(q)] = 2;
    for (const Vec2& p : P)
        if (const int q = first.locate(p).quad; q >= 0) inked[size_t(q)] = 1;
    return inked;
}

// The vertices of `l` that `keep` quads use, renumbered; the other quads and
// vertices dropped.
void keep_quads(Lattice& l, const std::vector<char>& keep) {
    std::vector<int> index(l.first.size(), -1);
    Lattice out;
    out.cell = l.cell;
    for (size_t q = 0; q < l.quads.size(); ++q) {
        if (!keep[q]) continue;
        Quad nq;
        for (size_t k = 0; k < 4; ++k) {
            int& v = index[size_t(l.quads[q][k])];
            if (v < 0) {
                v = int(out.first.size());
                out.first.push_back(l.first[size_t(l.quads[q][k])]);
                out.second.push_back(l.second[size_t(l.quads[q][k])]);
            }
            nq[k] = v;
        }
        out.quads.push_back(nq);
    }
    l = std::move(out);
}

// Jacobi steps of ARAP's global step for the vertices not `held`: each
// moves to the mean of where its edges' rest shape, turned by their
// rotation, puts it from its neighbours; until no quad is folded.
void relax(Lattice& l, const std::vector<Vec2>& aligned, const std::vector<char>& held, int steps) {
    const std::vector<std::pair<int, int>> edges = lattice_edges(l);
    std::vector<double> angle;
    for (int it = 0; it < steps && folded_count(l) > 0; ++it) {
        local_rotations(l, aligned, edges, angle);
        std::vector<Vec2> sum(l.second.size(), Vec2(0, 0));
        std::vector<int> n(l.second.size(), 0);
        for (const auto& [i, j] : edges) {
            const Vec2 r = rotated_rest_edge(aligned, angle, i, j);
            sum[size_t(i)] += l.second[size_t(j)] + r, ++n[size_t(i)];
            sum[size_t(j)] += l.second[size_t(i)] - r, ++n[size_t(j)];
        }
        for (size_t v = 0; v < l.second.size(); ++v)
            if (!held[v] && n[v] > 0) l.second[v] = sum[v] / double(n[v]);
    }
}

// A fitted lattice's margin relaxed where it folds: the vertices no inked
// quad uses (where no ink pulls, the fit can leave the quads turned over)
// move as rigidly as possible towards the aligned lattice, the inked quads'
// vertices held. A lattice with no fold is left as it is.
void relax_margin(Lattice& l, const std::vector<Vec2>& aligned, const std::vector<Vec2>& P, const std::vector<Vec2>& Q) {
    if (folded_count(l) == 0) return;
    const std::vector<char> inked = inked_quads(l, P, Q);
    std::vector<char> held(l.first.size(), 0);
    for (size_t q = 0; q < l.quads.size(); ++q)
        if (inked[q])
            for (int v : l.quads[q]) held[size_t(v)] = 1;
    relax(l, aligned, held, 200);
}

// Quads without key-1 ink still folded are cut off (key-2 ink there
// follows its nearest quad, as beyond the lattice).
void cut_folded_margin(Lattice& l, const std::vector<Vec2>& P, const std::vector<Vec2>& Q) {
    if (folded_count(l) == 0) return;
    const std::vector<char> inked = inked_quads(l, P, Q);
    std::vector<char> keep(l.quads.size(), 1);
    for (size_t q = 0; q < l.quads.size(); ++q)
        if (inked[q] != 1 && is_folded(l, l.second, l.quads[q])) keep[q] = 0;
    keep_quads(l, keep);
}

// Stage 2 over the rigidities, rigid to flexible: a level is kept only when
// it brings the ink closer (by level_gain). The fit after the stiff levels
// (rigidity >= 1) is what says whether the keys show the same shape: softer
// lattices can fold one shape onto another.
// Returns the rigidity of the softest level kept (0 when none was).
double fit_levels(Registration& r, const FitInk& ink, const RegistrationParams& params) {
    const std::vector<Vec2>& P = ink.P;
    const Ink& key2 = ink.key2;
    const PointIndex& q_index = ink.q_index;
    const std::vector<Vec2>& Q = key2.points;
    const std::vector<Vec2> aligned = r.lattice.second;
    double kept = 0;
    for (double rigidity : params.rigidity) {
        Lattice trial = r.lattice;
        fit_lattice(trial, aligned, rigidity, ink, params);
        relax_margin(trial, aligned, P, Q);
        const RegistrationFit fit = residuals(warp_points(trial, P), Q, q_index, params.threads);
        if (fit.mean < params.level_gain * r.fit.mean) {
            r.lattice = std::move(trial);
            r.fit = fit;
            kept = rigidity;
        }
        if (rigidity >= 1) r.stiff_fit = r.fit;
    }
    return kept;
}

// Stage 3, fold-free: no quad turned over on key 2, where it would tangle
// any stroke that lands there. Where the fit folds quads, the edges of the
// folded quads are made 4 times stiffer and the level refitted, a round at
// a time (at most 16): the stiffness grows only where the lattice turns
// over, and the ink elsewhere keeps its fit. Of the rounds whose residual
// is at most kUnfoldCost times the fit's, the one with the fewest folds is
// kept: where the keys' shapes fold onto each other (a sack squashing) a
// fold-free lattice would carry the ink far from key 2's, and the review
// flags the frames that keep folds (lattice_fold).
constexpr double kUnfoldCost = 1.5;
void stiffen_folds(Registration& r, const std::vector<Vec2>& rest, double rigidity, const FitInk& ink,
                   const RegistrationParams& params) {
    size_t best_folds = folded_count(r.lattice);
    if (best_folds == 0 || rigidity <= 0) return;
    const double budget = kUnfoldCost * r.fit.mean;
    const std::vector<std::pair<int, int>> edges = lattice_edges(r.lattice);  // sorted
    const auto edge_index = [&](int a, int b) {
        return size_t(std::lower_bound(edges.begin(), edges.end(), std::make_pair(std::min(a, b), std::max(a, b))) -
                      edges.begin());
    };
    std::vector<double> gain(edges.size(), 1.0);
    Lattice l = r.lattice;
    for (int round = 0; round < 16 && best_folds > 0; ++round) {
        for (const Quad& q : l.quads) {
            if (!is_folded(l, l.second, q)) continue;
            for (int a = 0; a < 4; ++a)
                for (int b = a + 1; b < 4; ++b)
                    gain[edge_index(q[size_t(a)], q[size_t(b)])] *= 4;
        }
        fit_lattice(l, rest, rigidity, ink, params, &gain);
        relax_margin(l, rest, ink.P, ink.key2.points);
        const size_t folds = folded_count(l);
        if (folds >= best_folds) continue;
        const RegistrationFit fit = residuals(warp_points(l, ink.P), ink.key2.points, ink.q_index, params.threads);
        if (fit.mean > budget) continue;
        r.lattice = l;
        r.fit = fit;
        best_folds = folds;
    }
}

// Stage 4b, the last resort, by blending: each vertex keeps a weight w of
// its displacement from `target` (the global alignment, which folds
// nothing), second = target + w (now - target); a folded quad's vertices
// halve their weight, a round at a time, and after kHalvings rounds take
// the target itself. A quad whose four vertices are at the target is not
// folded, so the rounds end.
constexpr size_t kHalvings = 8;
void blend_towards(Lattice& l, const std::vector<Vec2>& target) {
    const std::vector<Vec2> fitted = l.second;
    std::vector<double> w(l.second.size(), 1.0);
    // Past the halvings each round zeroes a weight at least: n rounds at most.
    for (size_t round = 0; round <= kHalvings + l.second.size(); ++round) {
        const std::vector<int> folds = second_key_folds(l);
        if (folds.empty()) return;
        for (int q : folds)
            for (int v : l.quads[size_t(q)]) w[size_t(v)] = round < kHalvings ? 0.5 * w[size_t(v)] : 0.0;
        for (size_t v = 0; v < l.second.size(); ++v) l.second[v] = target[v] + w[v] * (fitted[v] - target[v]);
    }
}

// Twice the signed area of triangle abc (positive: clockwise on the page, y down).
double twice_area(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Pushes triangle (i, j, k) of P to twice-area `least` at least, each vertex
// along its gradient of the area, by the least motion (a position-based
// constraint projection).
void push_triangle(std::vector<Vec2>& P, int i, int j, int k, double least) {
    Vec2 &a = P[size_t(i)], &b = P[size_t(j)], &c = P[size_t(k)];
    const double area = twice_area(a, b, c);
    if (area >= least) return;
    const Vec2 gb(c.y - a.y, a.x - c.x), gc(a.y - b.y, b.x - a.x), ga = -(gb + gc);
    const double norm = glm::dot(ga, ga) + glm::dot(gb, gb) + glm::dot(gc, gc);
    if (!(norm > 0)) return;
    const double step = (least - area) / norm;
    a += step * ga;
    b += step * gb;
    c += step * gc;
}

// Stage 4a: each corner triangle of a folded quad (and of every quad that
// folds on the way) is pushed to kLeastAreaRatio of its area in `target`
// (the global alignment: a zoom shrinks every quad), sweep after sweep
// until none folds: a convex quad is not folded, and only the vertices of
// folded quads move, by the least they must.
constexpr double kLeastAreaRatio = 0.1;
constexpr int kProjectionSweeps = 200;
void project_folds(Lattice& l, const std::vector<Vec2>& target) {
    std::vector<char> active(l.quads.size(), 0);
    for (int sweep = 0; sweep < kProjectionSweeps; ++sweep) {
        bool folded = false;
        for (size_t q = 0; q < l.quads.size(); ++q)
            if (quad_is_folded(l.second, l.quads[q], l.cell)) active[q] = 1, folded = true;
        if (!folded) return;
        for (size_t q = 0; q < l.quads.size(); ++q) {
            if (!active[q]) continue;
            const Quad& v = l.quads[q];
            for (size_t k = 0; k < 4; ++k) {
                const int i = v[k], j = v[(k + 1) % 4], m = v[(k + 2) % 4];
                const double rest = twice_area(target[size_t(i)], target[size_t(j)], target[size_t(m)]);
                push_triangle(l.second, i, j, m, kLeastAreaRatio * rest);
            }
        }
    }
}

// Stage 4, no fold left (docs/method.md, "Automatic registration", step 6):
// the folds stage 3 could not remove cheaply hold key-1 ink, where the
// keys' shapes fold onto each other. On the Frite documents' keys the
// projection (4a) unfolds all 136 such quads; the mean residual grows 0.7%.
void unfold(Lattice& l, const std::vector<Vec2>& target) {
    project_folds(l, target);
    blend_towards(l, target);
}

// The global alignment of `l`'s first configuration: the affine map where
// it keeps orientation and area (det > 1e-3), else the translation it gives
// the lattice's centre (a mirrored or flattened map would fold every quad).
std::vector<Vec2> aligned_rest(const Lattice& l, const Affine& a) {
    std::vector<Vec2> target(l.first.size());
    if (a.a * a.d - a.b * a.c > 1e-3) {
        for (size_t v = 0; v < target.size(); ++v) target[v] = a(l.first[v]);
        return target;
    }
    Vec2 centre(0, 0);
    for (const Vec2& p : l.first) centre += p / double(l.first.size());
    for (size_t v = 0; v < target.size(); ++v) target[v] = l.first[v] + (a(centre) - centre);
    return target;
}

// Coarse to fine: a lattice of coarse_factor times the cell, fitted over
// the coarse rigidities, takes the smooth part of the motion (cells that
// span opposite sides of the drawing, before fine cells can slide along its
// strokes); the fine lattice starts from where it carries it.
void fit_coarse(Registration& r, const Affine& a, const FitInk& ink, const RegistrationParams& params) {
    const std::vector<Vec2>& P = ink.P;
    RegistrationParams coarse = params;
    coarse.cell = params.cell * params.coarse_factor;
    coarse.rigidity = params.coarse_rigidity;
    Registration c;
    c.fit = c.stiff_fit = r.fit;
    c.lattice = covering_lattice(P, coarse.cell, params.margin);
    for (Vec2& v : c.lattice.second) v = a(v);
    fit_levels(c, ink, coarse);
    r.lattice.second = warp_points(c.lattice, r.lattice.first);
    r.fit = r.stiff_fit = c.fit;
}

}  // namespace

size_t registration_quads(const std::vector<Stroke>& key1, const RegistrationParams& params) {
    return covering_quad_count(sample_points(key1, params.sample_step), params.cell, params.margin);
}

RegistrationFit in_place_fit(const std::vector<Stroke>& key1, const std::vector<Stroke>& key2,
                             const RegistrationParams& params) {
    const std::vector<Vec2> P = sample_points(key1, params.sample_step), Q = sample_points(key2, params.sample_step);
    if (P.empty() || Q.empty()) return {};
    return residuals(P, Q, PointIndex(Q));
}

Registration register_keys(const std::vector<Stroke>& key1, const std::vector<Stroke>& key2,
                           const RegistrationParams& params) {
    Registration r;
    const std::vector<Vec2> P = sample_points(key1, params.sample_step);
    const Ink ink2 = sample_ink(key2, params.sample_step);
    const std::vector<Vec2>& Q = ink2.points;
    r.lattice = covering_lattice(P, params.cell, params.margin);
    if (P.size() < 3 || Q.size() < 3) return r;
    const PointIndex q_index(Q);
    r.identity_fit = residuals(P, Q, q_index, params.threads);
    // The global alignment on ink sampled twice as coarsely (a quarter of the
    // points): it only has to find the affine part, which the lattice then refines.
    const Affine a = coarse_alignment(key1, key2, params);
    for (Vec2& v : r.lattice.second) v = a(v);
    std::vector<Vec2> moved(P.size());
    for (size_t i = 0; i < P.size(); ++i) moved[i] = a(P[i]);
    r.global_fit = residuals(moved, Q, q_index, params.threads);
    r.fit = r.stiff_fit = r.global_fit;
    const FitInk ink{P, ink2, q_index};
    if (params.coarse_factor > 1) fit_coarse(r, a, ink, params);
    const std::vector<Vec2> level_rest = r.lattice.second;
    const double softest = fit_levels(r, ink, params);
    stiffen_folds(r, level_rest, softest, ink, params);  // stage 3: fold-free where it costs little
    cut_folded_margin(r.lattice, P, Q);
    if (folded_count(r.lattice) > 0) {  // stage 4: fold-free at any cost
        unfold(r.lattice, aligned_rest(r.lattice, a));
        r.fit = residuals(warp_points(r.lattice, P), Q, q_index, params.threads);
    }
    return r;
}

}  // namespace ib
