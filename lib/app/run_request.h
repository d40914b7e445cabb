// What a run makes of a scene: which frames, whether it measures them, where
// density maps are computed, the GL context, threads and resource limits.
// The scene says what is animated and how (app/scene.h); the request, what
// to make of it. One request serves the run, its registration and its plan
// (needed_intervals, app/run_plan.h), so a farm job, a --frames list and a
// whole run pick their intervals by one rule.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "app/frame_range.h"
#include "app/limits.h"

namespace ib {

// Where density maps and covered densities are computed: the CPU engine
// (reference) or the GL one (lib/density/gl), which the run builds per job.
// Auto is resolved once per run (resolve_backend); a run given Auto runs on
// the CPU.
enum class Backend { Cpu, Gl, Auto };

// "cpu" | "gl" | "auto".
std::optional<Backend> parse_backend(const std::string& name);

// Auto on this machine: Gl when an EGL context reaches a hardware renderer
// (not llvmpipe or another software rasterizer), Cpu otherwise (also when
// GL was not built or no context opens). Cpu and Gl are returned as given.
// The same machine kind always resolves the same way, so its output is
// reproducible (docs/performance.md, "Defaults, and why").
Backend resolve_backend(Backend requested);

struct RunRequest {
    // Only these frames are made and written; only the intervals they need
    // are registered and synthesized, and a frame is the same whatever the
    // set (--frames, --interval, --changed-only: docs/farm.md). Default: all.
    FrameSet frames;
    bool metrics = false;  // compute E_f, E_p, E_s, E_m, E_d per inbetween (read-only)
    Backend backend = Backend::Cpu;
    std::string gl = "auto";  // GL context for PNG output and the GL backend: auto | osmesa | egl
    int threads = 1;          // outputs do not depend on it
    ResourceLimits limits;    // checked before any candidate is made
    // Called from the calling thread as frames are handed on: (done, total).
    std::function<void(size_t, size_t)> progress;
};

}  // namespace ib
