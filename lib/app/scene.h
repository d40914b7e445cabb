// A scene: the ordered key drawings with their frame numbers, the synthesis
// parameters, the strategy, the seed and the output options. Built from the
// command line or from a scene file (docs/formats.md, "Scene").
#pragma once

#include <climits>
#include <cstdint>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "geom/stroke.h"
#include "synth/interval.h"

namespace ib {

struct OutputOptions {
    std::string directory = "out";
    bool svg = true;
    bool json = false;
    std::string name = "frame";  // files are NAME_NNNN.ext
    // Only frames in [first_frame, last_frame] are written; the others are
    // still synthesized, so what is written does not depend on the range.
    long first_frame = LONG_MIN;
    long last_frame = LONG_MAX;
};

struct Scene {
    std::vector<std::string> key_paths;
    std::vector<Drawing> keys;
    std::vector<long> key_frames;  // strictly increasing
    SynthesisParams params;
    double max_segment = 4.0;      // key strokes are subdivided to this spacing, px
    uint64_t seed = 1;
    OutputOptions output;
};

// A key drawing from a .json or .svg file (by extension, else by content).
Drawing load_drawing(const std::string& path, Warnings& warnings);

// True when the file is a JSON scene file ("format": "inbetween-scene").
bool is_scene_file(const std::string& path);

// Reads a scene file; paths inside it are relative to the file's folder.
Scene load_scene_file(const std::string& path, Warnings& warnings);

// Frame numbers 0, n+1, 2(n+1), ... for keys with n inbetweens each.
std::vector<long> evenly_spaced_frames(size_t key_count, long inbetweens);

// Checks what a scene needs before running (frames increasing, parameters in
// range); throws a Usage or Input error.
void validate_scene(const Scene& scene);

}  // namespace ib
