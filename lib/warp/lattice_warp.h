// A Warp made of lattice units (a layer's lattice, or one per Frite group):
// each unit is ARAP-interpolated between its two key configurations
// (Sec. 3: key-1 strokes warped forward, key-2 strokes backward); points in
// no unit stay put.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "warp/arap.h"
#include "warp/lattice.h"
#include "warp/motion_path.h"
#include "warp/spacing.h"
#include "warp/warp.h"

namespace ib {

struct LatticeUnit {
    Lattice lattice;
    Spacing spacing;  // the unit's own timing on top of the interval's (Frite groups)
    // Lattice points that follow paths: hard constraints of its ARAP
    // interpolation (Frite's trajectories, warp/motion_path.h).
    std::vector<MotionPath> paths;
};

class LatticeWarp final : public Warp {
public:
    explicit LatticeWarp(std::vector<LatticeUnit> units);

    // Points are located in the unit's configuration of `side`; points outside
    // every quad get the nearest quad's extrapolated coordinates and are
    // reported through Embedding::first_outside.
    Embedding embed(KeySide side, const std::vector<Vec2>& points, int unit = kAnyUnit) const override;
    std::unique_ptr<FrameWarp> at(double t) const override;
    // The unit with a lattice vertex closest to any of the points.
    int nearest_unit(KeySide side, const std::vector<Vec2>& points) const override;
    double unit_time(int unit, double t) const override;

    size_t unit_count() const { return units_.size(); }
    const LatticeUnit& unit(size_t i) const;
    // Vertex positions of unit i at time t.
    std::vector<Vec2> vertices_at(size_t i, double t) const;

private:
    struct Prepared {
        LatticeUnit unit;
        mutable std::once_flag arap_once;
        mutable std::shared_ptr<const ArapData> arap;  // made by the first vertices_at
        std::unique_ptr<QuadLocator> locate[2];
    };
    std::vector<std::unique_ptr<Prepared>> units_;
};

}  // namespace ib
