// 8-bit RGBA images (straight alpha, rows top to bottom); encoded to PNG and
// GIF by render/image_codec.h.
#pragma once

#include <cstddef>
#include <cstdint>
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

}  // namespace ib
