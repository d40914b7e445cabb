// The seam between synthesis and registration: a Warp carries points of either
// key of an interval to their position at interpolation time t (paper Sec. 3:
// key strokes are warped forward from key 1 and backward from key 2).
// Embedding is split from evaluation (libigl's precompute / solve shape):
// points are embedded once per interval, evaluated once per frame.
#pragma once

#include <memory>
#include <vector>

#include "geom/stroke.h"

namespace ib {

struct Lattice;

enum class KeySide { First = 0, Second = 1 };

// Where points sit in a warp's parameter domain (for a lattice: a unit, a
// quad and bilinear coordinates; for the identity: the points themselves).
struct Embedding {
    KeySide side = KeySide::First;
    int unit = -1;               // warp unit (lattice) the points follow; -1: none, they stay put
    std::vector<int> quad;       // per point: its quad in the unit, or -1 (the identity: no quad)
    std::vector<Vec2> coords;    // per point: bilinear (u, v) in its quad; where quad is -1, the point itself
    int first_outside = -1;      // first point outside every quad of its unit (extrapolated), or -1
    // Points outside their unit: (u, v) is clamped to the nearest quad's
    // edge and `offset` (rest configuration, px) is carried by that quad's
    // similarity transform, so extrapolated parts of a stroke keep their
    // shape. Empty when every point lies inside.
    std::vector<Vec2> offset;
};

// Let the warp choose the unit that holds most of the points.
constexpr int kAnyUnit = -2;

// The warp evaluated at one time t.
class FrameWarp {
public:
    virtual ~FrameWarp() = default;
    // Positions at this frame's time of embedded points.
    virtual void apply(const Embedding& e, std::vector<Vec2>& out) const = 0;
    // Unit `unit`'s lattice and its vertices at this frame's time (what the
    // review checks for folds, app/review.h); null for a warp without
    // lattices or a unit it does not have.
    struct UnitShape {
        const Lattice* lattice = nullptr;
        const std::vector<Vec2>* vertices = nullptr;
    };
    virtual UnitShape unit_shape(int unit) const {
        (void)unit;
        return {};
    }
};

class Warp {
public:
    virtual ~Warp() = default;
    // Embeds points given in the configuration of key `side`, in unit
    // `unit` (kAnyUnit: the warp chooses; -1: none).
    virtual Embedding embed(KeySide side, const std::vector<Vec2>& points, int unit = kAnyUnit) const = 0;
    virtual std::unique_ptr<FrameWarp> at(double t) const = 0;
    // The unit nearest to the points in key `side`'s configuration, for
    // strokes that lie in none (they then follow it, extrapolated); -1 when
    // the warp has no units.
    virtual int nearest_unit(KeySide, const std::vector<Vec2>&) const { return -1; }
    // Where unit `unit` is in its motion when the interval is at t: its own
    // timing on top of the interval's (a Frite group's spacing); t for a
    // warp without units or points in none.
    virtual double unit_time(int unit, double t) const {
        (void)unit;
        return t;
    }
};

// Key drawings already registered (paper Fig. 6, 7): every point stays put.
class IdentityWarp final : public Warp {
public:
    Embedding embed(KeySide side, const std::vector<Vec2>& points, int unit = kAnyUnit) const override;
    std::unique_ptr<FrameWarp> at(double t) const override;
};

}  // namespace ib
