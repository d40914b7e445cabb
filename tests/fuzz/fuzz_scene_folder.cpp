// libFuzzer target: a scene folder as a user hands it over (app/scene,
// app/limits, app/auto_register): the input is up to four sections split by
// a line "===": scene.json, key1.json, key2.json and lattice.json, written
// into a folder and loaded as the CLI does (scene, lattices, limits small
// enough for a fuzzer, then automatic registration of what has no lattice).
// Only ib::Error may escape; what loads must hold together: frames increase,
// every lattice is within the quad limit, finite, and covers what it binds.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "app/auto_register.h"
#include "app/limits.h"
#include "app/scene.h"
#include "app/scene_file.h"
#include "fuzz_check.h"
#include "fuzz_sections.h"

namespace {

const char* const kFiles[] = {"scene.json", "key1.json", "key2.json", "lattice.json"};

std::filesystem::path folder() {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("inbetween_fuzz_scene_folder-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

void check_lattice(const ib::LatticeWarp& warp, long max_quads) {
    for (size_t u = 0; u < warp.unit_count(); ++u) {
        const ib::Lattice& l = warp.unit(u).lattice;
        ib::fuzz::require(long(l.quads.size()) <= max_quads, "lattice over the quad limit");
        for (size_t v = 0; v < l.first.size(); ++v)
            ib::fuzz::require(std::isfinite(l.first[v].x) && std::isfinite(l.first[v].y) &&
                                  std::isfinite(l.second[v].x) && std::isfinite(l.second[v].y),
                              "non-finite lattice vertex");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    static const std::filesystem::path dir = folder();
    const std::vector<std::string> files = fuzz::sections(std::string(reinterpret_cast<const char*>(data), size), 4);
    for (size_t i = 0; i < 4; ++i) {
        const std::filesystem::path p = dir / kFiles[i];
        if (i < files.size()) {
            std::ofstream(p, std::ios::binary) << files[i];
        } else {
            std::filesystem::remove(p);
        }
    }
    ResourceLimits limits;
    limits.points_per_stroke = 2000;
    limits.strokes_per_key = 200;
    limits.frames = 200;
    limits.lattice_quads = 400;
    limits.grid_cells = 200000;
    limits.candidate_points_per_key = 50000;
    Warnings warnings;
    Scene scene;
    try {
        scene = load_scene_file((dir / "scene.json").string(), warnings);
        validate_scene(scene);
        RunRequest request;
        request.limits = limits;
        check_limits(scene, request);
        register_intervals(scene, RegisterMode::Auto, warnings, request);
    } catch (const Error&) {
        return 0;
    }
    fuzz::require(scene.first_frame <= scene.last_frame, "frame range");
    for (const LayerTrack& track : scene.layers) {
        fuzz::require(track.intervals.size() + 1 == track.keys.size() || track.keys.empty(), "intervals per key");
        for (size_t k = 1; k < track.keys.size(); ++k)
            fuzz::require(track.keys[k - 1].frame < track.keys[k].frame, "key frames not increasing");
        for (const IntervalSpec& iv : track.intervals)
            if (iv.lattice) check_lattice(*iv.lattice, limits.lattice_quads);
    }
    return 0;
}
