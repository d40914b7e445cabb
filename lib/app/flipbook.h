// A shot as one self-contained HTML page (no network, no external script):
// a flipbook of its frames (play, pause, step, a slider, onion skin of the
// neighbouring frames, keys and frames that need review marked on the
// timeline, a "needs review" list that jumps to each), for `--format html`;
// and, for `inbetween check --report`, approved and new frames side by side
// with an overlay of the two (approved red, new blue), the verdict of each
// frame on the timeline, and the run's metrics plotted with their bounds
// (docs/check.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ib {

struct FlipbookFrame {
    long frame = 0;
    bool key = false;          // a layer shows one of its keys
    std::string svg;           // the frame's SVG as written (empty: not made)
    std::string approved_svg;  // `check`: the approved frame (empty: none)
    std::string verdict;       // `check`: identical, within, differs, missing, extra; empty for a run
    std::string detail;        // `check`: what differs
    std::string review;        // the review's reasons for the (new) frame; empty: not flagged
    std::string heat_map;      // `check`: a data: URI of its PNG's difference heat map (empty: none)
};

// One metric over the frames, with the bounds a check holds it to.
struct FlipbookPlot {
    std::string name;
    std::vector<std::pair<long, double>> points;    // (frame, value)
    std::vector<std::pair<long, double>> approved;  // `check`: the approved report's, drawn beside
    std::optional<double> low, high;
};

struct Flipbook {
    std::string title;
    std::string summary;  // `check`'s summary line (empty for a run)
    std::vector<FlipbookFrame> frames;  // in frame order
    std::vector<FlipbookPlot> plots;
};

std::string flipbook_html(const Flipbook& book);

}  // namespace ib
