// The table of functions the image-codec module (lib/render/oiio_module.cpp,
// built as inbetween_oiio.so with OpenImageIO) hands to its loader
// (render/image_codec.h). Both sides are built together by one compiler, so
// C++ types cross; errors come back as messages, never as exceptions.
#pragma once

#include <string>

#include "render/image.h"

namespace ib {

constexpr int kImageCodecApiVersion = 1;

struct ImageCodecApi {
    int version = kImageCodecApiVersion;
    // Each returns an empty string on success, else what failed.
    std::string (*encode_png)(const Image& image, std::string& bytes);
    std::string (*read_image)(const std::string& path, Image& image);
    // An animated GIF written to `path` a frame at a time.
    std::string (*gif_open)(const std::string& path, int width, int height, int fps, void*& gif);
    std::string (*gif_add)(void* gif, const Image& frame);
    // Finishes the file and frees `gif` (also after a failure).
    std::string (*gif_close)(void* gif);
};

}  // namespace ib

// The module's one exported symbol.
extern "C" const ib::ImageCodecApi* inbetween_image_codec();
