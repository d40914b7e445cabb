// A scene: per layer, its keys (frame numbers and strokes) and how it moves
// between consecutive keys (lattice warp, timing); plus the synthesis
// parameters, strategy, seed and output options. Built from key drawings on
// the command line, a scene file, or a Frite document (docs/formats.md).
#pragma once

#include <climits>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/auto_register.h"
#include "app/frame_range.h"
#include "app/output_options.h"
#include "app/run_request.h"
#include "app/scene_settings.h"
#include "core/diagnostics.h"
#include "core/error.h"
#include "geom/stroke.h"
#include "io/drawing_file.h"
#include "synth/interval.h"
#include "warp/lattice_warp.h"
#include "warp/spacing.h"

namespace ib {

// One key of one layer.
struct LayerKey {
    long frame = 0;
    int key_index = 0;           // the key's index in its layer (provenance)
    std::string source;          // where, for messages: the file, or file:line in a Frite document
    std::vector<Stroke> strokes; // as read; written verbatim at its frame
    std::string file;            // the file it came from ("" when made in memory)
};

// How a layer goes from one of its keys to the next.
// Its StrokeBinding (warp/stroke_binding.h): key stroke id -> lattice unit per
// side, extrapolation outside the lattice, and whether every unlisted key
// stroke must lie in a unit (lattice files).
struct IntervalSpec : StrokeBinding {
    std::shared_ptr<const LatticeWarp> lattice;  // null: no lattice (identity)
    std::string lattice_source;                  // the lattice file it was read from ("" if none)
    Spacing spacing;                             // frame time s -> interpolation time t
    // The second key is an end marker (Frite): the first key is shown, warped,
    // without synthesis.
    bool hold = false;
    // Set by automatic registration (app/auto_register) when it ran.
    std::optional<IntervalRegistration> registration;
};

struct LayerTrack {
    std::string name;
    std::vector<LayerKey> keys;           // frames strictly increasing
    std::vector<IntervalSpec> intervals;  // keys.size() - 1
};

// Its SceneSettings: parameters, seed and output options.
struct Scene : SceneSettings {
    double width = 0, height = 0;
    std::vector<LayerTrack> layers;
    // Frames [first, last] are produced; frames a layer has no key range for
    // leave that layer empty.
    long first_frame = 0, last_frame = 0;
};


// Frame numbers 0, n+1, 2(n+1), ... for keys with n inbetweens each.
std::vector<long> evenly_spaced_frames(size_t key_count, long inbetweens);

// What a scene is made from before its layers are assembled: key drawings
// with frame numbers and per-interval lattices and timing, and the settings.
struct SceneSpec : SceneSettings {
    std::vector<std::string> key_paths;
    std::vector<Drawing> keys;
    std::vector<long> key_frames;
    std::vector<Spacing> interval_spacing;            // one per interval (or empty: linear)
    // Per interval: layer name -> lattice file; the name "" applies to every
    // layer without its own.
    std::vector<std::map<std::string, std::string>> interval_lattice;
    bool extend_lattice = false;
};


// Command-line overrides of a loaded scene.
void respace_keys(Scene& scene, long inbetweens);        // keys at 0, n+1, 2(n+1), ... in every layer
void shift_frames(Scene& scene, long offset);          // every key frame + offset (--frame-offset)
void set_timing(Scene& scene, const Spacing& spacing);   // every interval
void set_lattices(Scene& scene, const std::vector<std::string>& files, Warnings& warnings);  // one for all, or one per interval

// Builds the layer tracks, one per layer position: keys' layers pair
// by name when every key names them as the first does (in any order), else
// by position (warning where the names differ);
// lattices are loaded; a layer without a lattice whose keys' bounding boxes
// differ much gets a warning (it is probably not registered).
Scene assemble_scene(const SceneSpec& spec, Warnings& warnings);

// Loads a lattice file into an interval (its warp and stroke assignments).
void load_interval_lattice(const std::string& path, IntervalSpec& spec, Warnings& warnings);

// Checks what a scene needs before running; throws a Usage or Input error.
void validate_scene(const Scene& scene);

// The density maps' grid over the scene's canvas (Sec. 3.2): the one every
// stage of a run of the scene uses.
GridSpec density_grid(const Scene& scene);

// The frames a run makes: the request's, within the scene's.
FrameSet frames_to_make(const Scene& scene, const RunRequest& request);

// How synthesis sees an interval's registration: its lattice (or `identity`
// when it has none) and stroke bindings. `identity` must outlive it.
IntervalWarp interval_warp(const IntervalSpec& spec, const Warp& identity);

}  // namespace ib
