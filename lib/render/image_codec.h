// PNG and GIF encoding (and reading images back, for tests) through
// OpenImageIO, which lives in a module opened when a run first needs it:
// linking it would load ~260 shared libraries at every start, also for
// SVG-only runs (docs/performance.md, "Startup"). Outputs carry no time or
// host metadata, so they are byte-stable.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/shared_library.h"
#include "render/image.h"
#include "render/image_codec_api.h"

namespace ib {

// Where the module is looked for: only in $INBETWEEN_MODULE_DIR when that is
// set; else, in order, beside the executable (the build folder), in
// ../lib/inbetween from it (an installation), and in the build folder this
// library was built in.
std::vector<std::string> image_codec_candidates();

class ImageCodec {
public:
    // Loads the module; a Usage error (exit code 2) when it is not installed.
    ImageCodec();

    // PNG bytes (compression level 6); throws an Output error naming `name`.
    std::string encode_png(const Image& image, const std::string& name) const;
    // Reads a PNG (or any format OIIO reads) as RGBA; throws an Input error.
    Image read_image(const std::string& path) const;
    const ImageCodecApi& api() const { return *api_; }

private:
    SharedLibrary module_;
    const ImageCodecApi* api_ = nullptr;
};

// An animated GIF (looping, `fps` frames per second) written a frame at a
// time to a private temporary file, so no frame is held in memory.
class GifEncoder {
public:
    GifEncoder(const ImageCodec& codec, int fps, std::string name);
    ~GifEncoder();
    GifEncoder(const GifEncoder&) = delete;
    GifEncoder& operator=(const GifEncoder&) = delete;

    // Frames must all have the first frame's size.
    void add(const Image& frame);
    // The GIF's bytes; throws an Output error naming `name`.
    std::string finish();

private:
    const ImageCodec& codec_;
    int fps_;
    std::string name_, temporary_;
    void* gif_ = nullptr;
    int width_ = 0, height_ = 0;
};

}  // namespace ib
