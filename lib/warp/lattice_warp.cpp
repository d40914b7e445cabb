#include "warp/lattice_warp.h"

namespace ib {

namespace {

class LatticeFrame final : public FrameWarp {
public:
    LatticeFrame(std::vector<const Lattice*> lattices, std::vector<std::vector<Vec2>> vertices)
        : lattices_(std::move(lattices)), vertices_(std::move(vertices)) {}

    void apply(const Embedding& e, std::vector<Vec2>& out) const override {
        out.resize(e.coords.size());
        if (e.unit < 0) {
            out = e.coords;
            return;
        }
        const Lattice& l = *lattices_[size_t(e.unit)];
        const std::vector<Vec2>& V = vertices_[size_t(e.unit)];
        for (size_t i = 0; i < e.coords.size(); ++i)
            out[i] = e.cell[i] < 0 ? e.coords[i] : bilinear(V, l.quads[size_t(e.cell[i])], e.coords[i].x, e.coords[i].y);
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
        p->arap = arap_precompute(p->unit.lattice);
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
        e.cell.assign(points.size(), -1);
        e.coords = points;
        return e;
    }
    const QuadLocator& loc = *units_[size_t(unit)]->locate[s];
    e.cell.resize(points.size());
    e.coords.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        LatticeCoords c = loc.locate(points[i]);
        if (c.quad < 0) {
            if (e.first_outside < 0) e.first_outside = int(i);
            c = loc.nearest(points[i]);
        }
        if (c.quad < 0) {  // no quad can hold it at all: leave it in place
            e.cell[i] = -1;
            e.coords[i] = points[i];
        } else {
            e.cell[i] = c.quad;
            e.coords[i] = Vec2(c.u, c.v);
        }
    }
    return e;
}

const LatticeUnit& LatticeWarp::unit(size_t i) const { return units_[i]->unit; }

std::vector<Vec2> LatticeWarp::vertices_at(size_t i, double t) const {
    return arap_solve(*units_[i]->arap, units_[i]->unit.spacing(t));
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
