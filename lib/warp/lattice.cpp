#include "warp/lattice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace ib {

bool inverse_bilinear(const std::vector<Vec2>& P, const Quad& q, const Vec2& p, double& u, double& v) {
    const Vec2 a = P[size_t(q[0])], b = P[size_t(q[1])], c = P[size_t(q[2])], d = P[size_t(q[3])];
    // f(u, v) = a + u e + v f + uv g - p.
    const Vec2 e = b - a, f = d - a, g = a - b + c - d;
    u = 0.5;
    v = 0.5;
    const double scale = std::max({std::fabs(e.x), std::fabs(e.y), std::fabs(f.x), std::fabs(f.y), 1e-300});
    for (int it = 0; it < 50; ++it) {
        const Vec2 r = a + u * e + v * f + u * v * g - p;
        const Vec2 du = e + v * g, dv = f + u * g;
        const double det = du.x * dv.y - du.y * dv.x;
        if (std::fabs(det) < 1e-14 * scale * scale) return false;
        const double su = (r.x * dv.y - r.y * dv.x) / det;
        const double sv = (du.x * r.y - du.y * r.x) / det;
        u -= su;
        v -= sv;
        if (!std::isfinite(u) || !std::isfinite(v)) return false;
        if (std::fabs(su) + std::fabs(sv) < 1e-14) break;
    }
    const Vec2 r = a + u * e + v * f + u * v * g - p;
    return std::hypot(r.x, r.y) <= 1e-9 * std::max(1.0, scale);
}

static double outside_distance(double u, double v) {
    const double du = u < 0 ? -u : (u > 1 ? u - 1 : 0);
    const double dv = v < 0 ? -v : (v > 1 ? v - 1 : 0);
    return du + dv;
}

namespace {

std::vector<BBox> quad_boxes(const Lattice& lattice, const std::vector<Vec2>& positions) {
    std::vector<BBox> boxes;
    for (const Quad& q : lattice.quads) {
        BBox b;
        for (int k : q) b.add(positions[size_t(k)]);
        boxes.push_back(b);
    }
    return boxes;
}

// Buckets the size of a typical quad in this configuration (the file's
// `cell` is informative and may not match the vertices): the median extent.
double typical_extent(const std::vector<BBox>& boxes) {
    std::vector<double> extents;
    for (const BBox& b : boxes) {
        const double e = std::max(b.hi.x - b.lo.x, b.hi.y - b.lo.y);
        if (std::isfinite(e) && e > 0) extents.push_back(e);
    }
    if (extents.empty()) return 1.0;
    std::nth_element(extents.begin(), extents.begin() + long(extents.size() / 2), extents.end());
    return extents[extents.size() / 2];
}

}  // namespace

QuadLocator::QuadLocator(const Lattice& lattice, const std::vector<Vec2>& positions)
    : lattice_(lattice), positions_(positions), boxes_(quad_boxes(lattice, positions)),
      buckets_(typical_extent(boxes_)) {
    // A degenerate (collapsed) quad spanning absurdly many buckets is only
    // found by nearest().
    for (size_t i = 0; i < boxes_.size(); ++i) buckets_.insert_box(boxes_[i].lo, boxes_[i].hi, uint32_t(i));
}

LatticeCoords QuadLocator::locate(const Vec2& p) const {
    const std::vector<uint32_t>* ids = buckets_.at(buckets_.bucket_of(p));
    if (!ids) return {};
    for (uint32_t q : *ids) {
        const int i = int(q);
        const BBox& b = boxes_[size_t(i)];
        const double eps = 1e-9 * (1 + (b.hi.x - b.lo.x) + (b.hi.y - b.lo.y));
        if (p.x < b.lo.x - eps || p.x > b.hi.x + eps || p.y < b.lo.y - eps || p.y > b.hi.y + eps) continue;
        double u = 0, v = 0;
        if (inverse_bilinear(positions_, lattice_.quads[size_t(i)], p, u, v) && outside_distance(u, v) <= 1e-9)
            return {i, u, v};
    }
    return {};
}

LatticeCoords QuadLocator::nearest(const Vec2& p) const {
    LatticeCoords found = locate(p);
    if (found.quad >= 0) return found;
    LatticeCoords best;
    double best_d = std::numeric_limits<double>::infinity();
    auto consider = [&](int i) {
        double u = 0, v = 0;
        if (!inverse_bilinear(positions_, lattice_.quads[size_t(i)], p, u, v)) return;
        const double d = outside_distance(u, v);
        if (d < best_d || (d == best_d && i < best.quad)) {
            best_d = d;
            best = {i, u, v};
        }
    };
    // Rings of buckets around p; one more ring after the first hit, since a
    // quad of the next ring can still be nearer in (u, v).
    const Bucket c = buckets_.bucket_of(p);
    int stop_at = -1;
    for (int r = 0; r <= 8 && (stop_at < 0 || r <= stop_at); ++r) {
        buckets_.for_each_in_ring(c, r, [&](const std::vector<uint32_t>& ids) {
            for (uint32_t i : ids) consider(int(i));
            return true;
        });
        if (best.quad >= 0 && stop_at < 0) stop_at = r + 1;
    }
    if (best.quad < 0)
        for (size_t i = 0; i < lattice_.quads.size(); ++i) consider(int(i));
    return best;
}

LatticeCoords QuadLocator::closest_boundary_point(const Vec2& p) const {
    LatticeCoords best;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < lattice_.quads.size(); ++i) {
        const BBox& b = boxes_[i];
        const double bx = std::max({b.lo.x - p.x, 0.0, p.x - b.hi.x}), by = std::max({b.lo.y - p.y, 0.0, p.y - b.hi.y});
        if (bx * bx + by * by >= best_d2) continue;
        const Quad& q = lattice_.quads[i];
        // Edges c0c1 (v = 0), c1c2 (u = 1), c2c3 (v = 1), c3c0 (u = 0); bilinear is linear along them.
        for (int e = 0; e < 4; ++e) {
            const Vec2 a = positions_[size_t(q[size_t(e)])], c = positions_[size_t(q[size_t((e + 1) % 4)])];
            const Vec2 ac = c - a;
            const double len2 = glm::dot(ac, ac);
            const double s = len2 > 0 ? std::clamp(glm::dot(p - a, ac) / len2, 0.0, 1.0) : 0.0;
            const Vec2 d = p - (a + s * ac);
            const double d2 = glm::dot(d, d);
            if (d2 >= best_d2) continue;
            best_d2 = d2;
            const double uv[4][2] = {{s, 0}, {1, s}, {1 - s, 1}, {0, 1 - s}};
            best = {int(i), uv[e][0], uv[e][1]};
        }
    }
    return best;
}

namespace {

// The grid cells (row, column) within `margin` cells of a point.
std::set<std::pair<long, long>> covered_cells(const std::vector<Vec2>& points, double cell, int margin) {
    std::set<std::pair<long, long>> cells;
    for (const Vec2& p : points) {
        const long cx = long(std::floor(p.x / cell)), cy = long(std::floor(p.y / cell));
        for (long dy = -margin; dy <= margin; ++dy)
            for (long dx = -margin; dx <= margin; ++dx) cells.insert({cy + dy, cx + dx});
    }
    return cells;
}

}  // namespace

size_t covering_quad_count(const std::vector<Vec2>& points, double cell, int margin) {
    return covered_cells(points, cell, margin).size();
}

Lattice covering_lattice(const std::vector<Vec2>& points, double cell, int margin) {
    Lattice l;
    l.cell = cell;
    std::map<std::pair<long, long>, int> vertex;  // grid corner -> index
    auto corner = [&](long gx, long gy) {
        auto [it, inserted] = vertex.try_emplace({gy, gx}, int(l.first.size()));
        if (inserted) l.first.push_back(Vec2(gx * cell, gy * cell));
        return it->second;
    };
    for (const auto& [r, c] : covered_cells(points, cell, margin)) {
        l.quads.push_back({corner(c, r), corner(c + 1, r), corner(c + 1, r + 1), corner(c, r + 1)});
    }
    l.second = l.first;
    return l;
}

double quad_twice_area(const std::vector<Vec2>& P, const Quad& q) {
    auto cross = [](const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; };
    const Vec2 &a = P[size_t(q[0])], &b = P[size_t(q[1])], &c = P[size_t(q[2])], &d = P[size_t(q[3])];
    return cross(a, b) + cross(b, c) + cross(c, d) + cross(d, a);
}

bool quad_is_bowtie(const std::vector<Vec2>& P, const Quad& q) {
    // Whether segments pq and rs cross at a point inside both.
    auto cross = [](const Vec2& p, const Vec2& q2, const Vec2& r, const Vec2& s) {
        auto side = [](const Vec2& a, const Vec2& b, const Vec2& c) {
            return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        };
        const double d1 = side(p, q2, r), d2 = side(p, q2, s), d3 = side(r, s, p), d4 = side(r, s, q2);
        return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
    };
    const Vec2 &a = P[size_t(q[0])], &b = P[size_t(q[1])], &c = P[size_t(q[2])], &d = P[size_t(q[3])];
    return cross(a, b, c, d) || cross(b, c, d, a);
}

bool quad_is_folded(const std::vector<Vec2>& P, const Quad& q, double cell) {
    return quad_is_bowtie(P, q) || 0.5 * quad_twice_area(P, q) <= 1e-6 * cell * cell;
}

std::vector<int> second_key_folds(const Lattice& l) {
    std::vector<int> folds;
    for (size_t q = 0; q < l.quads.size(); ++q)
        if (quad_is_folded(l.second, l.quads[q], l.cell)) folds.push_back(int(q));
    return folds;
}

}  // namespace ib
