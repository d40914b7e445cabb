// What a run writes and where (a scene file's "output" block and the
// command line's output options): formats, folder, names, PNG rendering.
// A scene carries them (app/scene.h), apart from what it animates; which
// frames a run makes is its RunRequest's (app/run_request.h).
#pragma once

#include <optional>
#include <string>

#include "app/frame_naming.h"
#include "app/frame_range.h"
#include "core/error.h"

namespace ib {

struct OutputOptions {
    std::string directory = "out";
    bool svg = true;
    bool json = false;
    bool png = false;
    bool html = false;               // NAME.html: the shot as a flipbook page (app/flipbook.h)
    double scale = 1.0;              // PNG size = canvas x scale
    bool transparent = false;        // PNG background: white, or transparent
    bool sheet = false;              // NAME_sheet.png: onion-skin contact sheet of the frames
    int gif_fps = 0;                 // > 0: NAME.gif, the frames as an animated GIF
    std::string name = "frame";  // files are NAME_NNNN.ext
    // -o's file pattern ("frame.####.png"), when given: frames are named by
    // it, and `name` is its shot_name().
    std::optional<FrameNaming> pattern;
    // A scene's output.directory that leaves the scene's folder: refused
    // (validate_output_directory) unless -o names the folder instead.
    std::optional<Error> directory_refused;
};

// Names the frames by the pattern file name `file` ("frame.####.png",
// docs/cli.md "Frame names"): the pattern, its shot_name(), and unless
// `formats_given` the format of its extension. Returns why it cannot (and
// changes nothing), or "".
std::string use_frame_pattern(OutputOptions& output, const std::string& file, bool formats_given);

// How the frame files are named: the pattern, or NAME_NNNN.ext.
FrameNaming frame_naming(const OutputOptions& output);

// Turns on output format `name` ("svg", "json", "png" or "html"); false for another name.
bool enable_output_format(OutputOptions& output, const std::string& name);

// Why `name` cannot prefix output files (empty when it can): it must be a
// plain file name, no '/', '\\', NUL or control characters, not "." or "..".
std::string file_prefix_problem(const std::string& name);

}  // namespace ib
