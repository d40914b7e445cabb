// Turning a synthesized sequence into files: one SVG (and/or JSON) per
// frame, named NAME_NNNN.ext with at least 4 digits; written all-or-nothing.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/scene.h"
#include "app/sequence.h"

namespace ib {

// File name (without folder) of a frame: e.g. frame_0007.svg.
std::string frame_file_name(const OutputOptions& o, long frame, long max_frame, const std::string& extension);

// Every output file as (path, content), in frame order; frames outside the
// requested range are skipped.
std::vector<std::pair<std::string, std::string>> render_outputs(const Scene& scene, const SequenceResult& result);

#ifdef INBETWEEN_HAVE_GL
class StrokeRenderer;
struct Image;
// The onion-skin contact sheet: a thumbnail per frame, keys in light grey,
// frames in black (paper Fig. 1).
Image contact_sheet(StrokeRenderer& renderer, const Scene& scene, const std::vector<const OutputFrame*>& frames);
#endif

// Writes the files as one OutputSet: all land, or none does and the folder
// keeps what it held; an Output error is thrown. Returns the paths written.
std::vector<std::string> write_outputs(const std::string& directory,
                                       const std::vector<std::pair<std::string, std::string>>& files);

// Throws a Usage error when an output file is one of the inputs (the same
// file, through any path or link), before anything is written.
void refuse_overwriting_inputs(const std::vector<std::pair<std::string, std::string>>& files,
                               const std::vector<std::string>& inputs);

// The files a scene was read from: its keys' sources (a Frite key's
// "path:line" counts as its path).
std::vector<std::string> scene_inputs(const Scene& scene);

}  // namespace ib
