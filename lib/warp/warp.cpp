#include "warp/warp.h"

namespace ib {

namespace {
class IdentityFrame final : public FrameWarp {
public:
    void apply(const Embedding& e, std::vector<Vec2>& out) const override { out = e.coords; }
};
}  // namespace

Embedding IdentityWarp::embed(KeySide side, const std::vector<Vec2>& points, int) const {
    Embedding e;
    e.side = side;
    e.quad.assign(points.size(), -1);
    e.coords = points;
    return e;
}

std::unique_ptr<FrameWarp> IdentityWarp::at(double) const { return std::make_unique<IdentityFrame>(); }

}  // namespace ib
