// Scene files (docs/formats.md, "Scene"): the keys form (key drawings
// shared by every layer) and the layered form (each layer its keys and
// intervals), read into a Scene with its settings (app/parameter_table).
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "app/scene.h"
#include "core/diagnostics.h"
#include "io/drawing_file.h"

namespace ib {

// True when the file is a JSON scene file ("format": "inbetween-scene").
bool is_scene_file(const std::string& path);

// How a scene's key drawings are read: read_drawing_file, or
// key_without_strokes where only the scene's frames are needed (`plan`).
using DrawingReader = Drawing (*)(const std::string& path, Warnings& warnings);

// A key drawing whose file is checked but not parsed: it must exist and be a
// regular file; the drawing has one layer without strokes (so the scene
// keeps one track) and a 1 x 1 canvas. `plan` needs no more.
Drawing key_without_strokes(const std::string& path, Warnings& warnings);

// Which keys are read how. By default every key with `read`; with `only`,
// a farm job's: the keys first..last with `read`, every other key as its
// outline (read_drawing_outline: canvas and layer names, no strokes), all
// the scene's tracks need of a key the job does not draw (docs/farm.md).
struct KeyReading {
    DrawingReader read = read_drawing_file;
    std::optional<std::pair<size_t, size_t>> only;

    Drawing operator()(size_t key, const std::string& path, Warnings& warnings) const;
};

// Reads a scene file, in either form (keys shared by all layers, or a list
// of layers each with its own keys and intervals); paths inside it are
// relative to the file's folder. `reading.only` applies to the keys form;
// the layered form reads every key with `reading.read`.
Scene load_scene_file(const std::string& path, Warnings& warnings, const KeyReading& reading = {});
// The same from the file's text. Not text alone: the key drawings it names
// are read as `reading` says and its lattice files from disk, relative to
// the folder of `path` (which also names it in messages).
Scene parse_scene(const std::string& text, const std::string& path, Warnings& warnings,
                  const KeyReading& reading = {});

}  // namespace ib
