#include "warp/lattice_warp.h"

#include <algorithm>
#include <mutex>

namespace ib {

namespace {

// The similarity (scale and rotation, as a 2x2 matrix [a -b; b a]) that
// best carries quad q from `rest` to `now`, from its two mean edge vectors.
void quad_similarity(const std::vector<Vec2>& rest, const std::vector<Vec2>& now, const Quad& q, double& a, double& b) {
    auto edges = [&](const std::vector<Vec2>& P, Vec2& eu, Vec2& ev) {
        eu = 0.5 * ((P[size_t(q[1])] - P[size_t(q[0])]) + (P[size_t(q[2])] - P[size_t(q[3])]));
        ev = 0.5 * ((P[size_t(q[3])] - P[size_t(q[0])]) + (P[size_t(q[2])] - P[size_t(q[1])]));
    };
    Vec2 ru, rv, nu, nv;
    edges(rest, ru, rv);
    edges(now, nu, nv);
    // Least squares over the two edge pairs: minimize sum |S r - n|^2.
    const double den = glm::dot(ru, ru) + glm::dot(rv, rv);
    if (!(den > 0)) {
        a = 1;
        b = 0;
        return;
    }
    a = (glm::dot(ru, nu) + glm::dot(rv, nv)) / den;
    b = (ru.x * nu.y - ru.y * nu.x + rv.x * nv.y - rv.y * nv.x) / den;
}

class LatticeFrame final : public FrameWarp {
public:
    LatticeFrame(std::vector<const Lattice*> lattices, std::vector<std::vector<Vec2>> vertices)
        : lattices_(std::move(lattices)), vertices_(std::move(vertices)) {}

    UnitShape unit_shape(int unit) const override {
        if (unit < 0 || size_t(unit) >= lattices_.size()) return {};
        return {lattices_[size_t(unit)], &vertices_[size_t(unit)]};
    }

    void apply(const Embedding& e, std::vector<Vec2>& out) const override {
        out.resize(e.coords.size());
        if (e.unit < 0) {
            out = e.coords;
            return;
        }
        const Lattice& l = *lattices_[size_t(e.unit)];
        const std::vector<Vec2>& V = vertices_[size_t(e.unit)];
        for (size_t i = 0; i < e.coords.size(); ++i) {
            if (e.quad[i] < 0) {
                out[i] = e.coords[i];
                continue;
            }
            const Quad& q = l.quads[size_t(e.quad[i])];
            out[i] = bilinear(V, q, e.coords[i].x, e.coords[i].y);
            if (e.offset.empty() || (e.offset[i].x == 0 && e.offset[i].y == 0)) continue;
            double a = 1, b = 0;
            quad_similarity(l.config(e.side), V, q, a, b);
            const Vec2 d = e.offset[i];
            out[i] += Vec2(a * d.x - b * d.y, b * d.x + a * d.y);
        }
    }

private:
    std::vector<const Lattice*> lattices_;  // owned by the LatticeWarp, which outlives its frames
    std::vector<std::vector<Vec2>> vertices_;
};

}  // namespace

LatticeWarp::LatticeWarp(std::vector<LatticeUnit> units) {
    for (LatticeUnit& u : units) {
        auto p = std::make_unique<Prepared>();
        p->unit = std::move(u);
        p->locate[0] = std::make_unique<QuadLocator>(p->unit.lattice, p->unit.lattice.first);
        p->locate[1] = std::make_unique<QuadLocator>(p->unit.lattice, p->unit.lattice.second);
        units_.push_back(std::move(p));
    }
}

Embedding LatticeWarp::embed(KeySide side, const std::vector<Vec2>& points, int unit) const {
    const int s = int(side);
    if (unit == kAnyUnit) {
        // The unit holding most points; none holding any: the points stay put.
        size_t best_count = 0;
        unit = -1;
        for (size_t u = 0; u < units_.size(); ++u) {
            size_t count = 0;
            for (const Vec2& p : points) count += units_[u]->locate[s]->locate(p).quad >= 0;
            if (count > best_count) {
                best_count = count;
                unit = int(u);
            }
        }
    }
    Embedding e;
    e.side = side;
    e.unit = unit;
    if (unit < 0 || size_t(unit) >= units_.size()) {
        e.unit = -1;
        e.quad.assign(points.size(), -1);
        e.coords = points;
        return e;
    }
    const QuadLocator& loc = *units_[size_t(unit)]->locate[s];
    e.quad.resize(points.size());
    e.coords.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        LatticeCoords c = loc.locate(points[i]);
        bool outside = false;
        if (c.quad < 0) {
            if (e.first_outside < 0) e.first_outside = int(i);
            c = loc.closest_boundary_point(points[i]);
            outside = c.quad >= 0;
        }
        if (c.quad < 0) {  // no quad can hold it at all: leave it in place
            e.quad[i] = -1;
            e.coords[i] = points[i];
            continue;
        }
        e.quad[i] = c.quad;
        if (!outside) {
            e.coords[i] = Vec2(c.u, c.v);
            continue;
        }
        // Anchored on the closest point of the lattice, the rest carried by
        // that quad's similarity (so a stroke's outside part keeps its shape).
        const double u = std::clamp(c.u, 0.0, 1.0), v = std::clamp(c.v, 0.0, 1.0);
        const Quad& q = units_[size_t(unit)]->unit.lattice.quads[size_t(c.quad)];
        e.coords[i] = Vec2(u, v);
        e.offset.resize(points.size(), Vec2(0, 0));
        e.offset[i] = points[i] - bilinear(units_[size_t(unit)]->unit.lattice.config(side), q, u, v);
    }
    return e;
}

int LatticeWarp::nearest_unit(KeySide side, const std::vector<Vec2>& points) const {
    int best = -1;
    double best_d2 = 0;
    const size_t step = std::max<size_t>(1, points.size() / 16);  // a few points of the stroke suffice
    for (size_t u = 0; u < units_.size(); ++u) {
        const Lattice& l = units_[u]->unit.lattice;
        const std::vector<Vec2>& V = side == KeySide::First ? l.first : l.second;
        for (size_t i = 0; i < points.size(); i += step)
            for (const Vec2& v : V) {
                const Vec2 d = v - points[i];
                const double d2 = glm::dot(d, d);
                if (best < 0 || d2 < best_d2) {
                    best = int(u);
                    best_d2 = d2;
                }
            }
    }
    return best;
}

const LatticeUnit& LatticeWarp::unit(size_t i) const { return units_[i]->unit; }

double LatticeWarp::unit_time(int unit, double t) const {
    return unit >= 0 && size_t(unit) < units_.size() ? units_[size_t(unit)]->unit.spacing(t) : t;
}

std::vector<Vec2> LatticeWarp::vertices_at(size_t i, double t) const {
    const Prepared& p = *units_[i];
    // Factored on first use, so that a lattice over the size limit is
    // refused (app/limits) before its system costs time and memory.
    std::call_once(p.arap_once, [&] {
        std::vector<LatticeCoords> held;
        for (const MotionPath& m : p.unit.paths) held.push_back({m.quad, m.u, m.v});
        p.arap = arap_precompute(p.unit.lattice, held);
    });
    const double s = p.unit.spacing(t);
    std::vector<Vec2> targets;  // each path's point at the unit's time
    for (const MotionPath& m : p.unit.paths) targets.push_back(m.at(s, t));
    return arap_solve(*p.arap, s, targets);
}

std::unique_ptr<FrameWarp> LatticeWarp::at(double t) const {
    std::vector<const Lattice*> lattices;
    std::vector<std::vector<Vec2>> vertices;
    for (size_t i = 0; i < units_.size(); ++i) {
        lattices.push_back(&units_[i]->unit.lattice);
        vertices.push_back(vertices_at(i, t));
    }
    return std::make_unique<LatticeFrame>(std::move(lattices), std::move(vertices));
}

}  // namespace ib
