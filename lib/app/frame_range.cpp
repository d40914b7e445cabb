#include "app/frame_range.h"

#include <charconv>
#include <cmath>

namespace ib {

namespace {

// The span's first frame at or after f (none past its last).
std::optional<long> first_at_or_after(const FrameSpan& s, long f) {
    if (f <= s.first) return s.first;
    if (f > s.last) return std::nullopt;
    // Unsigned: a span may run from LONG_MIN to LONG_MAX.
    const unsigned long past = (unsigned long)f - (unsigned long)s.first, step = (unsigned long)s.step;
    const unsigned long into = (past / step + (past % step != 0)) * step;
    if (into > (unsigned long)s.last - (unsigned long)s.first) return std::nullopt;
    return long((unsigned long)s.first + into);
}

// The span's last frame at or before f.
std::optional<long> last_at_or_before(const FrameSpan& s, long f) {
    if (f < s.first) return std::nullopt;
    if (f >= s.last) return s.last;
    const unsigned long past = (unsigned long)f - (unsigned long)s.first, step = (unsigned long)s.step;
    return long((unsigned long)s.first + past / step * step);
}

}  // namespace

FrameSet::FrameSet(const FrameRange& r) {
    spans_.clear();
    if (!r.empty()) spans_.push_back({r.first, r.last, 1});
}

std::optional<FrameSet> FrameSet::of_spans(std::vector<FrameSpan> spans) {
    std::sort(spans.begin(), spans.end(), [](const FrameSpan& a, const FrameSpan& b) { return a.first < b.first; });
    for (size_t i = 0; i < spans.size(); ++i) {
        if (spans[i].last < spans[i].first || spans[i].step < 1) return std::nullopt;
        if (i > 0 && spans[i].first <= spans[i - 1].last) return std::nullopt;
    }
    FrameSet set;
    set.spans_ = std::move(spans);
    return set;
}

bool FrameSet::contains(long f) const {
    const std::optional<long> n = next_at_or_after(f);
    return n && *n == f;
}

bool FrameSet::overlaps(long a, long b) const {
    const std::optional<long> n = next_at_or_after(a);
    return n && *n <= b;
}

std::optional<long> FrameSet::next_at_or_after(long f) const {
    for (const FrameSpan& s : spans_)
        if (const std::optional<long> n = first_at_or_after(s, f)) return n;
    return std::nullopt;
}

double FrameSet::count() const {
    double n = 0;
    for (const FrameSpan& s : spans_) n += std::floor((double(s.last) - double(s.first)) / double(s.step)) + 1;
    return n;
}

FrameSet FrameSet::within(const FrameRange& r) const {
    FrameSet out;
    out.spans_.clear();
    for (const FrameSpan& s : spans_) {
        const std::optional<long> a = first_at_or_after(s, r.first), b = last_at_or_before(s, r.last);
        if (a && b && *a <= *b) out.spans_.push_back({*a, *b, s.step});
    }
    return out;
}

namespace {

// A frame number at [pos, end) of `text`, >= 0.
bool read_number(const std::string& text, size_t pos, size_t end, long& value) {
    if (pos >= end) return false;
    const auto r = std::from_chars(text.data() + pos, text.data() + end, value);
    return r.ec == std::errc() && r.ptr == text.data() + end && value >= 0;
}

Parsed<FrameSpan> parse_item(const std::string& text, size_t pos, size_t end) {
    const auto fail = [&](const std::string& what) {
        return Parsed<FrameSpan>(ParseError{pos, what + " in \"" + text.substr(pos, end - pos) + "\""});
    };
    const size_t dash = text.find('-', pos), x = text.find('x', pos);
    const size_t dash_end = std::min(dash, end), x_end = std::min(x, end);
    FrameSpan s;
    if (!read_number(text, pos, std::min(dash_end, x_end), s.first)) return fail("expected a frame number >= 0");
    if (dash_end == end) {
        if (x_end != end) return fail("a step needs a range A-BxN");
        s.last = s.first;
        return s;
    }
    if (x_end < dash_end) return fail("a step follows the range: A-BxN");
    if (dash_end + 1 == end) {
        s.last = LONG_MAX;  // A-: to the end
        return s;
    }
    if (!read_number(text, dash_end + 1, x_end, s.last)) return fail("expected the range's last frame after '-'");
    if (x_end != end && (!read_number(text, x_end + 1, end, s.step) || s.step < 1))
        return fail("expected a step >= 1 after 'x'");
    if (s.last < s.first) return fail("the range is empty");
    s.last = s.first + (s.last - s.first) / s.step * s.step;
    return s;
}

}  // namespace

Parsed<FrameSet> parse_frame_list(const std::string& text) {
    std::vector<FrameSpan> spans;
    for (size_t pos = 0;;) {
        const size_t comma = std::min(text.find(',', pos), text.size());
        const Parsed<FrameSpan> item = parse_item(text, pos, comma);
        if (!item) return item.error();
        spans.push_back(*item);
        if (comma == text.size()) break;
        pos = comma + 1;
    }
    const std::optional<FrameSet> set = FrameSet::of_spans(spans);
    if (!set) return ParseError{0, "the items of \"" + text + "\" overlap"};
    return *set;
}

}  // namespace ib
