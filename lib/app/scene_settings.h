// What a scene file and the command line both set, whatever the scene
// animates: synthesis parameters, key subdivision, seed and output options.
// Every field a user can set by name is a row of the parameter table
// (app/parameter_table.h).
#pragma once

#include <cstdint>

#include "app/output_options.h"
#include "synth/synthesis_params.h"

namespace ib {

struct SceneSettings {
    SynthesisParams params;
    double max_segment = 4.0;  // key strokes are subdivided to this spacing, px
    uint64_t seed = 1;
    OutputOptions output;
};

}  // namespace ib
