// How a run names its frame files: NAME_NNNN.ext by default (at least 4
// digits, more where the last frame needs them), or a pipeline's pattern
// given to -o (docs/cli.md, "Frame names"): "frame.####.png" (a digit per
// '#'), "frame.@@@@.png" (a digit per '@', as oiiotool) or
// "frame.%04d.png" (printf's, as ffmpeg and oiiotool).
#pragma once

#include <optional>
#include <string>

#include "core/parsed.h"

namespace ib {

struct FrameNaming {
    std::string prefix;          // before the number: "frame_", "shot/frame." less the folder
    std::optional<int> digits;   // zero-padded to this many; none: max(4, the last frame's)
    std::string suffix;          // between the number and ".ext"
    std::string extension;       // a pattern's own ("png"), empty when it has none

    // NAME_NNNN.ext.
    static FrameNaming prefixed(const std::string& name);

    // The file name of `frame` (a scene whose last frame is `max_frame`) in `extension`'s format.
    std::string file_name(long frame, long max_frame, const std::string& extension) const;
    // The frame number of a file named this way as svg, json or png (any
    // digit count), or nullopt for another name.
    std::optional<long> frame_of(const std::string& file) const;
    // What names the shot's own files (NAME.html, NAME.gif, NAME_sheet.png):
    // the prefix less a trailing '.', '_' or '-', or "frame".
    std::string shot_name() const;
};

// Whether a file name holds a frame pattern: '#', '@' or a printf %d.
bool has_frame_pattern(const std::string& file);

// A pattern file name (no folder): one run of '#' or '@', or one %d / %0Nd,
// and an optional extension svg, json or png after it.
Parsed<FrameNaming> parse_frame_pattern(const std::string& file);

}  // namespace ib
