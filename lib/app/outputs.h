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

// Writes the files atomically; on any failure, files already written by this
// call are removed and an Output error is thrown. Returns the paths written.
std::vector<std::string> write_outputs(const std::string& directory,
                                       const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace ib
