#include <catch2/catch.hpp>

#include "render/image.h"
#include "render/image_codec_api.h"

using namespace ib;

TEST_CASE("images are RGBA rows, filled with a colour when made", "[render][image]") {
    Image im(3, 2, 10, 20, 30, 40);
    REQUIRE(im.rgba.size() == 3 * 2 * 4);
    CHECK(int(im.pixel(2, 1)[0]) == 10);
    CHECK(int(im.pixel(2, 1)[3]) == 40);
    im.pixel(1, 1)[1] = 99;
    CHECK(int(im.rgba[(1 * 3 + 1) * 4 + 1]) == 99);  // row-major, y down
    const Image white(1, 1);
    CHECK(white.rgba == std::vector<uint8_t>{255, 255, 255, 255});
    // The codec module's table says which version of this interface it speaks.
    CHECK(ImageCodecApi{}.version == kImageCodecApiVersion);
}
