// A range of frame numbers [first, last], both included: a scene's frames,
// a run's output range (--frames), a farm job's.
#pragma once

#include <algorithm>

namespace ib {

struct FrameRange {
    long first = 0, last = -1;

    bool empty() const { return last < first; }
    // How many frames (as a double: a range may span all of long).
    double count() const { return empty() ? 0.0 : double(last) - double(first) + 1; }
    bool contains(long f) const { return first <= f && f <= last; }
    // Whether any frame in [a, b] is in the range.
    bool overlaps(long a, long b) const { return a <= last && b >= first; }
    // The frames in both.
    FrameRange intersect(const FrameRange& o) const { return {std::max(first, o.first), std::min(last, o.last)}; }
};

}  // namespace ib
