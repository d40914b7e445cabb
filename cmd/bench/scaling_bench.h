// inbetween_bench --scaling: what a frame costs against canvas size (the same
// drawing scaled) and against the number of key strokes (docs/performance.md,
// "Scaling"), stage by stage, so that a user can predict the cost of a shot.
#pragma once

#include <string>

namespace bench {

// Prints both tables (ms per frame, one thread, medians of `reps`); 0 on success.
int run_scaling_bench(const std::string& samples, int reps);

}  // namespace bench
