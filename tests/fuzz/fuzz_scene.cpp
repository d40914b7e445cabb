// libFuzzer target: scene files (app/scene). The scene is read from a folder
// holding two small key drawings and a lattice, so that inputs naming
// "key1.json", "key2.json" or "lattice.json" reach the assembly stage.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "app/scene.h"
#include "app/scene_file.h"
#include "fuzz_check.h"

namespace {

std::string scene_folder() {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("inbetween_fuzz_scene-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const char* key = R"({"format":"inbetween-drawing","version":1,"canvas":{"width":64,"height":64},
"layers":[{"name":"a","strokes":[{"id":1,"thickness":2,"points":[[8,8],[30,20],[50,50]]}]}]})";
    std::ofstream(dir / "key1.json") << key;
    std::ofstream(dir / "key2.json") << key;
    std::ofstream(dir / "lattice.json")
        << R"({"format":"inbetween-lattice","version":1,"units":[{"cell":64,"quads":[[0,1,2,3]],)"
           R"("first":[[0,0],[64,0],[64,64],[0,64]],"second":[[4,0],[68,0],[68,64],[4,64]]}]})";
    return (dir / "scene.json").string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace ib;
    static const std::string path = scene_folder();
    const std::string text(reinterpret_cast<const char*>(data), size);
    Warnings warnings;
    Scene scene;
    try {
        scene = parse_scene(text, path, warnings);
        validate_scene(scene);
    } catch (const Error&) {
        return 0;
    }
    fuzz::require(scene.first_frame <= scene.last_frame, "frame range");
    fuzz::require(std::isfinite(scene.width) && std::isfinite(scene.height), "canvas");
    fuzz::require(std::isfinite(scene.params.strategy.beta), "beta");
    for (const LayerTrack& track : scene.layers) {
        fuzz::require(track.intervals.size() + 1 == track.keys.size(), "intervals per key");
        for (size_t k = 1; k < track.keys.size(); ++k)
            fuzz::require(track.keys[k - 1].frame < track.keys[k].frame, "key frames not increasing");
    }
    return 0;
}
