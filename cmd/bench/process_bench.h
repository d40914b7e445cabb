// inbetween_bench --process: the executable as a pipeline runs it, one
// process per measurement (startup, a whole SVG run, peak memory against
// frame count, threads), medians of wall time and peak RSS; with a baseline
// executable, the same rows for it in the same run.
#pragma once

#include <string>

namespace bench {

int run_process_bench(const std::string& inbetween, const std::string& baseline, const std::string& samples, int reps);

}  // namespace bench
