// A small interval with two parts, for the tests of synthesis' stages: two
// keys with one stroke left of x = 100 (unit 0) and one right of it (unit
// 1), each stroke with its own candidates, in a warp that moves unit 0 by
// (10 t, 0) and unit 1 by (0, 20 t).
#pragma once

#include "support.h"
#include "synth/candidates.h"
#include "synth/interval_layout.h"

namespace ib::test {

class TwoUnitWarp final : public Warp {
public:
    static Vec2 shift(int unit, double t) { return unit == 0 ? Vec2(10 * t, 0) : Vec2(0, 20 * t); }

    Embedding embed(KeySide side, const std::vector<Vec2>& points, int unit) const override {
        Embedding e;
        e.side = side;
        e.unit = unit >= 0 ? unit : (!points.empty() && points[0].x < 100 ? 0 : 1);
        e.quad.assign(points.size(), 0);
        e.coords = points;
        return e;
    }
    std::unique_ptr<FrameWarp> at(double t) const override { return std::make_unique<Frame>(t); }

private:
    class Frame final : public FrameWarp {
    public:
        explicit Frame(double t) : t_(t) {}
        void apply(const Embedding& e, std::vector<Vec2>& out) const override {
            out = e.coords;
            for (Vec2& p : out) p += shift(e.unit, t_);
        }

    private:
        double t_;
    };
};

// Every point embedded in unit 0 (as given), which never moves; with
// `first_outside` 0, every stroke is reported outside that unit.
class StillUnitWarp final : public Warp {
public:
    explicit StillUnitWarp(int first_outside = -1) : first_outside_(first_outside) {}
    Embedding embed(KeySide side, const std::vector<Vec2>& points, int) const override {
        Embedding e = IdentityWarp().embed(side, points);
        e.unit = 0;
        e.first_outside = first_outside_;
        return e;
    }
    std::unique_ptr<FrameWarp> at(double) const override { return IdentityWarp().at(0); }

private:
    int first_outside_;
};

struct TwoPartInterval {
    std::vector<Stroke> strokes[2];
    std::vector<Candidate> candidates[2];
    TwoUnitWarp warp;

    // Key k's strokes: a left one (id 10 k) and a right one (id 10 k + 1),
    // key 2's `offset` px below key 1's; `per_stroke` candidates each: the
    // stroke itself, then copies shifted 1 px, 2 px, ... to the right.
    explicit TwoPartInterval(int per_stroke = 2, double offset = 2) {
        for (int k = 0; k < 2; ++k) {
            const double y = 50 + k * offset;
            strokes[k] = {line_stroke(10 * k, {20, y}, {80, y}, 16), line_stroke(10 * k + 1, {120, y}, {180, y}, 16)};
            for (int i = 0; i < 2; ++i)
                for (int c = 0; c < per_stroke; ++c) {
                    Candidate cand;
                    cand.key_stroke_index = i;
                    cand.key_stroke_id = strokes[k][size_t(i)].id;
                    cand.index = c;
                    cand.points = strokes[k][size_t(i)].points;
                    for (Vec2& p : cand.points) p.x += c;
                    candidates[k].push_back(cand);
                }
        }
    }
    KeyLayerInput key(int k) const { return {k, "key" + std::to_string(k + 1), &strokes[k], &candidates[k]}; }
    IntervalWarp registration() const {
        IntervalWarp r;
        r.warp = &warp;
        return r;
    }
};

}  // namespace ib::test
