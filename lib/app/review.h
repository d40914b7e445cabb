// Which frames need a person (docs/metrics.md, "Review"): each inbetween's
// review signals (synth/frame_review.h), its interval's registration and the
// popping from the frame before it, against documented thresholds, give the
// frame its reasons; a frame with any reason is flagged.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/auto_register.h"
#include "synth/frame_synthesis.h"

namespace ib {

// A tripped threshold: its name and the number that tripped it, with unit.
struct ReviewReason {
    std::string name;
    double value = 0;
    std::string unit;  // "px", "quads", "strokes", "" (a ratio or share)
    std::string text() const;  // "ghosting=14 px", "ink_ratio=1.82"
};

struct Review {
    std::vector<ReviewReason> reasons;
    bool flagged() const { return !reasons.empty(); }
    std::string text() const;  // reasons joined by ';' ("" when none)
    std::vector<std::string> texts() const;  // each reason's text()
    // Adds `other`'s reasons (another layer of the frame); a reason both
    // have keeps the worse value, the one further from 1.
    void merge(const Review& other);
};

// The thresholds (docs/metrics.md gives the measurement behind each).
struct ReviewThresholds {
    double ghosting_px = 10;       // the keys at t lie further apart than this (p75)
    double registration_px = 8;    // the interval's registration residual (mean) above this
    int folded_quads = 2;          // inked lattice quads turned over at t, at least
    double stretch = 4;            // an inked quad's area this many times its keys' (or 1/this)
    double coverage = 0.35;        // a part's key ink covered less than this
    double ink_low = 0.6, ink_high = 1.6;  // rendered ink over the keys' outside this
    double density_error = 0.3;    // E_d above this
    double popping = 0.45;         // share of ink appearing or vanishing from the frame before...
    double popping_jump = 3;       // ...and this many times the step before it
    int tangles = 4;               // strokes folding back where their key strokes do not, at least
    double off_canvas = 0.05;      // share of the frame's points off the canvas beyond the keys'
    // A drawing of less ink than this (its keys at t, px of stroke) is a
    // speck: only where it lies is judged (ghosting, the canvas).
    double speck_length = 150;
};

// Popping between consecutive frames of one interval, read from which key
// strokes they draw: strokes of a key stroke the previous frame drew fewer
// (or more) times appear (or vanish), as the paper's stroke matching pairs
// strokes of one key stroke only (Sec. 4, E_p). Fed in frame order; the
// first frame is compared with the interval's first key.
class PopTracker {
public:
    explicit PopTracker(const std::vector<Stroke>& first_key);
    // The share of the ink of `frame` and the frame before that appears or
    // vanishes between them.
    double step(const FrameSynthesis& frame);
    double previous_step() const { return previous_step_; }  // the last step's share (0 before any)

private:
    // Per (side, key stroke): how many strokes and their total length.
    struct Drawn {
        int count = 0;
        double length = 0;
    };
    std::vector<Drawn> drawn_[2];
    double previous_step_ = 0;
};

// The reasons of one layer's inbetween: its signals, the interval's automatic
// registration (when it ran) and its popping (this step and the one before).
Review review_frame(const ReviewSignals& signals, const std::optional<IntervalRegistration>& registration,
                    double popping, double popping_before, const ReviewThresholds& thresholds = {});

// "3 of 46 frames need review: 10 (lattice_fold), 11, 12 (ghosting)":
// flagged frames in order, each run of frames with the same reasons followed
// by their names; three or more consecutive frames as a range (14-20); past
// 12 runs, the rest counted ("and 40 more"). `frames` and `reviews` are the
// inbetweens the run wrote.
std::string review_summary(const std::vector<long>& frames, const std::vector<Review>& reviews);

}  // namespace ib
