#include "app/frame_naming.h"

#include <algorithm>
#include <cstring>
#include <tuple>

namespace ib {

namespace {

bool is_frame_extension(const std::string& e) { return e == "svg" || e == "json" || e == "png"; }

// A printf conversion at `pos` ("%d" or "%04d": zero-padded, as frame
// numbers are): its length and width.
std::optional<std::pair<size_t, int>> printf_digits(const std::string& s, size_t pos) {
    if (s[pos] != '%') return std::nullopt;
    size_t i = pos + 1;
    if (i < s.size() && s[i] != '0' && s[i] != 'd') return std::nullopt;
    int width = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9' && width < 100) width = width * 10 + (s[i++] - '0');
    if (i >= s.size() || s[i] != 'd') return std::nullopt;
    return std::make_pair(i + 1 - pos, std::max(1, width));
}

}  // namespace

FrameNaming FrameNaming::prefixed(const std::string& name) {
    FrameNaming n;
    n.prefix = name + "_";
    return n;
}

std::string FrameNaming::file_name(long frame, long max_frame, const std::string& ext) const {
    const int width = digits ? *digits : std::max<int>(4, int(std::to_string(max_frame).size()));
    std::string n = std::to_string(frame);
    if (int(n.size()) < width) n.insert(0, size_t(width) - n.size(), '0');
    return prefix + n + suffix + "." + ext;
}

std::optional<long> FrameNaming::frame_of(const std::string& file) const {
    const size_t dot = file.rfind('.');
    if (dot == std::string::npos || !is_frame_extension(file.substr(dot + 1))) return std::nullopt;
    const std::string stem = file.substr(0, dot);
    if (stem.size() <= prefix.size() + suffix.size() || stem.compare(0, prefix.size(), prefix) != 0 ||
        stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) != 0)
        return std::nullopt;
    const std::string number = stem.substr(prefix.size(), stem.size() - prefix.size() - suffix.size());
    if (number.size() > 12 || number.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    return std::stol(number);
}

std::string FrameNaming::shot_name() const {
    std::string name = prefix;
    while (!name.empty() && std::strchr("._-", name.back())) name.pop_back();
    return name.empty() ? "frame" : name;
}

bool has_frame_pattern(const std::string& file) {
    for (size_t i = 0; i < file.size(); ++i)
        if (file[i] == '#' || file[i] == '@' || printf_digits(file, i)) return true;
    return false;
}

Parsed<FrameNaming> parse_frame_pattern(const std::string& file) {
    size_t start = std::string::npos, length = 0;
    int width = 0;
    for (size_t i = 0; i < file.size(); ++i) {
        size_t len = 0;
        int w = 0;
        if (file[i] == '#' || file[i] == '@') {
            len = size_t(std::find_if(file.begin() + long(i), file.end(), [&](char c) { return c != file[i]; }) -
                         (file.begin() + long(i)));
            w = int(len);
        } else if (const auto p = printf_digits(file, i)) {
            std::tie(len, w) = *p;
        }
        if (len == 0) continue;
        if (start != std::string::npos)
            return ParseError{i, "\"" + file + "\" holds two frame numbers; give one '#' run, '@' run or %0Nd"};
        start = i;
        length = len;
        width = w;
        i += len - 1;
    }
    if (start == std::string::npos) return ParseError{0, "\"" + file + "\" holds no frame number ('#', '@' or %0Nd)"};
    FrameNaming n;
    n.prefix = file.substr(0, start);
    n.digits = width;
    n.suffix = file.substr(start + length);
    const size_t dot = n.suffix.rfind('.');
    if (dot != std::string::npos) {
        n.extension = n.suffix.substr(dot + 1);
        n.suffix.resize(dot);
        if (!is_frame_extension(n.extension))
            return ParseError{start + length + dot, "\"" + file + "\": frames are .svg, .json or .png, not ." + n.extension};
    }
    return n;
}

}  // namespace ib
