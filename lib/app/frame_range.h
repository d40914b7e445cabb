// Frame numbers: a range [first, last] (a scene's frames, a farm job's), and
// a set of ranges with steps (a run's output frames: --frames
// "1001-1010,1020-1030x2", the way oiiotool reads frame lists).
#pragma once

#include <algorithm>
#include <climits>
#include <optional>
#include <string>
#include <vector>

#include "core/parsed.h"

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

// Every step-th frame of [first, last], from first (last is on a step).
struct FrameSpan {
    long first = 0, last = -1, step = 1;
    friend bool operator==(const FrameSpan& a, const FrameSpan& b) {
        return a.first == b.first && a.last == b.last && a.step == b.step;
    }
};

// Frames as spans in increasing order whose [first, last] do not overlap;
// by default every frame.
class FrameSet {
public:
    FrameSet() : spans_{{LONG_MIN, LONG_MAX, 1}} {}
    explicit FrameSet(const FrameRange& r);
    // Spans in any order; nullopt when two overlap or one is empty.
    static std::optional<FrameSet> of_spans(std::vector<FrameSpan> spans);

    bool contains(long f) const;
    // Whether any frame of the set lies in [a, b].
    bool overlaps(long a, long b) const;
    // The set's first frame at or after f.
    std::optional<long> next_at_or_after(long f) const;
    bool empty() const { return spans_.empty(); }
    long first() const { return spans_.front().first; }  // of a set that is not empty
    long last() const { return spans_.back().last; }
    // How many frames (as a double: a set may span all of long).
    double count() const;
    // The set's frames within `r`.
    FrameSet within(const FrameRange& r) const;
    const std::vector<FrameSpan>& spans() const { return spans_; }

private:
    std::vector<FrameSpan> spans_;
};

// An oiiotool frame list: comma-separated items A, A-B or A-BxN (every Nth
// frame from A), and A- (A to the end); frame numbers >= 0. The items must
// not overlap.
Parsed<FrameSet> parse_frame_list(const std::string& text);

}  // namespace ib
