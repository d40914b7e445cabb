// One frame's selection problem for the tests of Algorithms 1 and 2 and their
// reference: candidates, D* (on the CPU engine and as a map) and targets.
#pragma once

#include "density/density_engine.h"
#include "density/density_map.h"
#include "synth/selection.h"
#include "support.h"

namespace ib::test {

// Two sets of parallel strokes around y = 200: side 1 long, side 2 short.
struct SelectionFixture {
    DensityParams dp;
    GridSpec grid = GridSpec::for_canvas(400, 400, dp);
    std::vector<FrameCandidate> cands;
    DensityMap target{grid};           // for the naive reference
    CpuDensityEngine engine{grid, dp};  // the same D*, for the exact selection

    explicit SelectionFixture(double t) {
        for (int i = 0; i < 12; ++i) {
            const double y = 190 + 2.0 * i;
            add(KeySide::First, {100, y}, {300, y + (i % 3)});
        }
        for (int i = 0; i < 30; ++i) {
            const double x = 100 + 7.0 * i, y = 195 + (i % 5) * 2.0;
            add(KeySide::Second, {x, y}, {x + 40, y + 1});
        }
        // D* from the first 4 of each side, blended at t.
        for (size_t i = 0; i < cands.size(); ++i) {
            const bool first = cands[i].side == KeySide::First;
            const int local = first ? int(i) : int(i) - 12;
            if (local < 4) {
                stamp_polyline(cands[i].points, dp, first ? 1 - t : t, target);
                engine.stamp(cands[i].points, first ? 1 - t : t, 0.0);
            }
        }
        targets.t = t;
        targets.key_length[0] = 4 * 200;
        targets.key_length[1] = 4 * 40;
    }
    void add(KeySide side, Vec2 a, Vec2 b, int key_stroke = -1) {
        FrameCandidate c;
        c.side = side;
        c.key_stroke = key_stroke >= 0 ? key_stroke : int(cands.size());
        for (int k = 0; k <= 20; ++k) c.points.push_back(a + (b - a) * (k / 20.0));
        c.length = arc_length(c.points);
        cands.push_back(c);
    }
    SelectionTargets targets;
};


}  // namespace ib::test
