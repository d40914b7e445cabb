// 8-bit RGBA images (straight alpha, rows top to bottom) and PNG / GIF
// encoding with OpenImageIO, in memory, with no time or host metadata.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ib {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width * height * 4

    Image() = default;
    Image(int w, int h, uint8_t r = 255, uint8_t g = 255, uint8_t b = 255, uint8_t a = 255);
    uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    const uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// PNG bytes (compression level 6); throws an Output error naming `name`.
std::string encode_png(const Image& image, const std::string& name);
// Reads a PNG (or any format OIIO reads) as RGBA; throws an Input error.
Image read_image_file(const std::string& path);
// An animated GIF of equally sized frames at `fps` frames per second, looping.
std::string encode_gif(const std::vector<Image>& frames, int fps, const std::string& name);

}  // namespace ib
