#include "warp/arap.h"

#include <cmath>
#include <queue>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "core/check.h"
#include "core/error.h"

namespace ib {

struct ArapData {
    struct Triangle {
        std::array<int, 3> v;
        Eigen::Matrix<double, 3, 2> G;  // J(V) = [x y]^T-rows times G: J_r = V_r G
        double area = 0;
        double theta = 0;               // rotation angle of A = R(θ) S
        Eigen::Matrix2d S;              // symmetric stretch
    };
    size_t n = 0;
    std::vector<Triangle> triangles;
    std::vector<int> component;          // connected part of each vertex
    std::vector<int> pinned;             // one vertex per part, removed from the system
    std::vector<int> reduced;            // vertex -> unknown index, -1 for pinned
    std::vector<Vec2> centroid_first, centroid_second;  // per part
    std::vector<int> part_size;
    // Held points: their corners and bilinear weights; parts holding one.
    std::vector<std::array<int, 4>> held_vertices;
    std::vector<std::array<double, 4>> held_weights;
    std::vector<char> part_held;
    double penalty = 0;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    bool has_unknowns = false;
};

namespace {

// A = R(θ) S with S = R(θ)^T A symmetric: tan θ = (A10 - A01) / (A00 + A11).
void polar(const Eigen::Matrix2d& A, double& theta, Eigen::Matrix2d& S) {
    theta = std::atan2(A(1, 0) - A(0, 1), A(0, 0) + A(1, 1));
    Eigen::Matrix2d R;
    R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
    S = R.transpose() * A;
    S(0, 1) = S(1, 0) = 0.5 * (S(0, 1) + S(1, 0));
}

}  // namespace

namespace {

// Each quad as triangles (c0 c1 c2) and (c0 c2 c3): the rest-shape gradient
// G, area, and the polar decomposition of the first -> second map.
void make_triangles(const Lattice& lattice, ArapData& d) {
    const auto& P = lattice.first;
    const auto& Q = lattice.second;
    for (const Quad& quad : lattice.quads) {
        for (const std::array<int, 3> tri : {std::array<int, 3>{quad[0], quad[1], quad[2]},
                                             std::array<int, 3>{quad[0], quad[2], quad[3]}}) {
            ArapData::Triangle T;
            T.v = tri;
            const Vec2 p0 = P[size_t(tri[0])], p1 = P[size_t(tri[1])], p2 = P[size_t(tri[2])];
            Eigen::Matrix2d E;  // rest edges as columns
            E << p1.x - p0.x, p2.x - p0.x, p1.y - p0.y, p2.y - p0.y;
            T.area = 0.5 * std::fabs(E.determinant());
            if (!(T.area > 1e-12)) {
                // A degenerate rest triangle constrains nothing.
                T.area = 0;
                T.G.setZero();
                T.S.setIdentity();
                d.triangles.push_back(T);
                continue;
            }
            const Eigen::Matrix2d Einv = E.inverse();
            // J = [v1 - v0, v2 - v0] Einv = [v0 v1 v2] D Einv with D = [-1 -1; 1 0; 0 1].
            Eigen::Matrix<double, 3, 2> D;
            D << -1, -1, 1, 0, 0, 1;
            T.G = D * Einv;
            const Vec2 q0 = Q[size_t(tri[0])], q1 = Q[size_t(tri[1])], q2 = Q[size_t(tri[2])];
            Eigen::Matrix2d F;
            F << q1.x - q0.x, q2.x - q0.x, q1.y - q0.y, q2.y - q0.y;
            polar(F * Einv, T.theta, T.S);
            d.triangles.push_back(T);
        }
    }
}

// Consistent angles: walk triangles over shared vertices (breadth first) and
// move each θ by 2π multiples to the nearest of its first-reached neighbour's.
void unwrap_angles(ArapData& d) {
    const size_t nt = d.triangles.size();
    std::vector<std::vector<int>> tris_of(d.n);
    for (size_t i = 0; i < nt; ++i)
        for (int v : d.triangles[i].v) tris_of[size_t(v)].push_back(int(i));
    std::vector<char> seen(nt, 0);
    for (size_t s = 0; s < nt; ++s) {
        if (seen[s]) continue;
        seen[s] = 1;
        std::queue<int> queue;
        queue.push(int(s));
        while (!queue.empty()) {
            const int a = queue.front();
            queue.pop();
            for (int v : d.triangles[size_t(a)].v)
                for (int b : tris_of[size_t(v)]) {
                    if (seen[size_t(b)]) continue;
                    seen[size_t(b)] = 1;
                    double& th = d.triangles[size_t(b)].theta;
                    th += 2 * M_PI * std::round((d.triangles[size_t(a)].theta - th) / (2 * M_PI));
                    queue.push(b);
                }
        }
    }
}

// Connected parts (over quads), one pinned vertex each (unless it holds a
// constrained point), and each part's vertex centroid in both configurations.
void find_parts(const Lattice& lattice, ArapData& d) {
    d.component.assign(d.n, -1);
    std::vector<std::vector<int>> nbr(d.n);
    for (const Quad& q : lattice.quads)
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                if (i != j) nbr[size_t(q[size_t(i)])].push_back(q[size_t(j)]);
    int parts = 0;
    for (size_t v = 0; v < d.n; ++v) {
        if (d.component[v] >= 0) continue;
        d.component[v] = parts;
        std::queue<int> queue;
        queue.push(int(v));
        while (!queue.empty()) {
            const int a = queue.front();
            queue.pop();
            for (int b : nbr[size_t(a)])
                if (d.component[size_t(b)] < 0) {
                    d.component[size_t(b)] = parts;
                    queue.push(b);
                }
        }
        ++parts;
    }
    d.centroid_first.assign(size_t(parts), Vec2(0, 0));
    d.centroid_second.assign(size_t(parts), Vec2(0, 0));
    d.part_size.assign(size_t(parts), 0);
    for (size_t v = 0; v < d.n; ++v) {
        const int c = d.component[v];
        d.centroid_first[size_t(c)] += lattice.first[v];
        d.centroid_second[size_t(c)] += lattice.second[v];
        ++d.part_size[size_t(c)];
    }
    for (int c = 0; c < parts; ++c) {
        d.centroid_first[size_t(c)] /= double(d.part_size[size_t(c)]);
        d.centroid_second[size_t(c)] /= double(d.part_size[size_t(c)]);
    }
    d.part_held.assign(size_t(parts), 0);
    for (const auto& q : d.held_vertices) d.part_held[size_t(d.component[size_t(q[0])])] = 1;
    std::vector<char> pinned(size_t(parts), 0);
    for (size_t v = 0; v < d.n; ++v) {
        const size_t c = size_t(d.component[v]);
        if (d.part_held[c] || pinned[c]) continue;
        pinned[c] = 1;
        d.pinned.push_back(int(v));
    }
}

// Each held point as its quad's corners and bilinear weights.
void hold_points(const Lattice& lattice, const std::vector<LatticeCoords>& held, ArapData& d) {
    for (const LatticeCoords& h : held) {
        IB_CHECK(h.quad >= 0 && size_t(h.quad) < lattice.quads.size());
        const Quad& q = lattice.quads[size_t(h.quad)];
        d.held_vertices.push_back({q[0], q[1], q[2], q[3]});
        d.held_weights.push_back({(1 - h.u) * (1 - h.v), h.u * (1 - h.v), h.u * h.v, (1 - h.u) * h.v});
    }
}

// L = sum_T area G G^T over the unknowns (pinned vertices held at 0), factored.
void factor_system(ArapData& d) {
    d.reduced.assign(d.n, 0);
    for (int v : d.pinned) d.reduced[size_t(v)] = -1;
    int m = 0;
    for (size_t v = 0; v < d.n; ++v)
        if (d.reduced[v] >= 0) d.reduced[v] = m++;
    if (m == 0) return;
    std::vector<Eigen::Triplet<double>> trips;
    for (const auto& T : d.triangles) {
        if (T.area == 0) continue;
        const Eigen::Matrix3d K = T.area * T.G * T.G.transpose();
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const int a = d.reduced[size_t(T.v[size_t(i)])], b = d.reduced[size_t(T.v[size_t(j)])];
                if (a >= 0 && b >= 0) trips.emplace_back(a, b, K(i, j));
            }
    }
    // Held points: penalty * (w . V - target)^2, a million times the mean stiffness.
    if (!d.held_vertices.empty()) {
        double stiffness = 0;
        for (const auto& T : d.triangles) stiffness += T.area * (T.G * T.G.transpose()).trace();
        d.penalty = 1e6 * std::max(stiffness / double(d.n), 1e-9);
        for (size_t h = 0; h < d.held_vertices.size(); ++h)
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) {
                    const int a = d.reduced[size_t(d.held_vertices[h][size_t(i)])];
                    const int b = d.reduced[size_t(d.held_vertices[h][size_t(j)])];
                    trips.emplace_back(a, b, d.penalty * d.held_weights[h][size_t(i)] * d.held_weights[h][size_t(j)]);
                }
    }
    // A vertex used by no non-degenerate triangle would make L singular.
    for (int i = 0; i < m; ++i) trips.emplace_back(i, i, 1e-12);
    Eigen::SparseMatrix<double> L(m, m);
    L.setFromTriplets(trips.begin(), trips.end());
    d.solver.compute(L);
    if (d.solver.info() != Eigen::Success) throw Error(ErrorKind::Input, "lattice ARAP system could not be factored");
    d.has_unknowns = true;
}

}  // namespace

std::shared_ptr<const ArapData> arap_precompute(const Lattice& lattice, const std::vector<LatticeCoords>& held) {
    auto data = std::make_shared<ArapData>();
    ArapData& d = *data;
    d.n = lattice.vertex_count();
    IB_CHECK(lattice.second.size() == d.n);
    make_triangles(lattice, d);
    unwrap_angles(d);
    hold_points(lattice, held, d);
    find_parts(lattice, d);
    factor_system(d);
    return data;
}

std::vector<Vec2> arap_solve(const ArapData& d, double t, const std::vector<Vec2>& targets) {
    IB_CHECK(targets.size() == d.held_vertices.size());
    std::vector<Vec2> out(d.n, Vec2(0, 0));
    if (d.has_unknowns) {
        const Eigen::Index m = d.solver.rows();
        Eigen::VectorXd bx = Eigen::VectorXd::Zero(m), by = Eigen::VectorXd::Zero(m);
        for (const auto& T : d.triangles) {
            if (T.area == 0) continue;
            // A(t) = R(tθ) ((1 - t) I + t S).
            const double a = t * T.theta;
            Eigen::Matrix2d R;
            R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
            const Eigen::Matrix2d A = R * ((1 - t) * Eigen::Matrix2d::Identity() + t * T.S);
            // Row r of the energy: area ||V_r G - A_r||^2 -> rhs area G A_r^T.
            const Eigen::Vector3d rx = T.area * T.G * A.row(0).transpose();
            const Eigen::Vector3d ry = T.area * T.G * A.row(1).transpose();
            for (int i = 0; i < 3; ++i) {
                const int k = d.reduced[size_t(T.v[size_t(i)])];
                if (k < 0) continue;
                bx[k] += rx[i];
                by[k] += ry[i];
            }
        }
        for (size_t h = 0; h < targets.size(); ++h)
            for (int i = 0; i < 4; ++i) {
                const int k = d.reduced[size_t(d.held_vertices[h][size_t(i)])];
                bx[k] += d.penalty * d.held_weights[h][size_t(i)] * targets[h].x;
                by[k] += d.penalty * d.held_weights[h][size_t(i)] * targets[h].y;
            }
        const Eigen::VectorXd x = d.solver.solve(bx), y = d.solver.solve(by);
        for (size_t v = 0; v < d.n; ++v) {
            const int k = d.reduced[v];
            if (k >= 0) out[v] = Vec2(x[k], y[k]);
        }
    }
    // Each part's centroid moves linearly between the keys (a part holding
    // a constrained point is placed by it).
    std::vector<Vec2> c(d.part_size.size(), Vec2(0, 0));
    for (size_t v = 0; v < d.n; ++v) c[size_t(d.component[v])] += out[v];
    for (size_t v = 0; v < d.n; ++v) {
        const size_t p = size_t(d.component[v]);
        if (d.part_held[p]) continue;
        const Vec2 target = (1 - t) * d.centroid_first[p] + t * d.centroid_second[p];
        out[v] += target - c[p] / double(d.part_size[p]);
    }
    return out;
}


}  // namespace ib
