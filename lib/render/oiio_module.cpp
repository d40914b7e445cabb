// The image-codec module: PNG and GIF through OpenImageIO, behind the
// function table of render/image_codec_api.h. Built as inbetween_oiio.so and
// opened by render/image_codec.cpp only when a run writes or reads images.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "render/image_codec_api.h"

namespace ib {

namespace {

std::string encode_png(const Image& image, std::string& bytes) {
    std::vector<unsigned char> buffer;
    OIIO::Filesystem::IOVecOutput proxy(buffer);
    auto out = OIIO::ImageOutput::create("out.png");
    if (!out || !out->supports("ioproxy") || !out->set_ioproxy(&proxy))
        return "no in-memory PNG writer: " + OIIO::geterror();
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", 6);
    if (!out->open("out.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.rgba.data()) || !out->close())
        return out->geterror();
    bytes.assign(buffer.begin(), buffer.end());
    return {};
}

// One pixel of `channels` 8-bit values as straight RGBA.
void to_rgba(const uint8_t* s, int channels, uint8_t* d) {
    if (channels >= 3) {
        d[0] = s[0];
        d[1] = s[1];
        d[2] = s[2];
    } else {
        d[0] = d[1] = d[2] = s[0];
    }
    d[3] = channels == 4 ? s[3] : (channels == 2 ? s[1] : 255);
}

std::string read_image(const std::string& path, Image& image) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return "cannot read image: " + OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    const size_t pixels = size_t(spec.width) * size_t(spec.height);
    std::vector<uint8_t> raw(pixels * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data()))
        return "cannot decode image: " + in->geterror();
    image.width = spec.width;
    image.height = spec.height;
    image.rgba.assign(pixels * 4, 0);
    for (size_t p = 0; p < pixels; ++p) to_rgba(&raw[p * size_t(spec.nchannels)], spec.nchannels, &image.rgba[p * 4]);
    in->close();
    return {};
}

struct Gif {
    std::unique_ptr<OIIO::ImageOutput> out;
    std::string path;
    OIIO::ImageSpec spec;
    bool started = false;
};

std::string gif_open(const std::string& path, int width, int height, int fps, void*& handle) {
    auto gif = std::make_unique<Gif>();
    gif->out = OIIO::ImageOutput::create(path);
    if (!gif->out) return "no GIF writer: " + OIIO::geterror();
    gif->path = path;
    gif->spec = OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::UINT8);
    const int rate[2] = {fps, 1};
    gif->spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    gif->spec.attribute("oiio:Movie", 1);
    gif->spec.attribute("gif:LoopCount", 0);
    handle = gif.release();
    return {};
}

std::string gif_add(void* handle, const Image& frame) {
    Gif& gif = *static_cast<Gif*>(handle);
    const auto mode = gif.started ? OIIO::ImageOutput::AppendSubimage : OIIO::ImageOutput::Create;
    gif.started = true;
    if (!gif.out->open(gif.path, gif.spec, mode) || !gif.out->write_image(OIIO::TypeDesc::UINT8, frame.rgba.data()))
        return gif.out->geterror();
    return {};
}

std::string gif_close(void* handle) {
    std::unique_ptr<Gif> gif(static_cast<Gif*>(handle));
    if (!gif->out->close()) return gif->out->geterror();
    return {};
}

const ImageCodecApi kApi{kImageCodecApiVersion, encode_png, read_image, gif_open, gif_add, gif_close};

}  // namespace

}  // namespace ib

extern "C" __attribute__((visibility("default"))) const ib::ImageCodecApi* inbetween_image_codec() { return &ib::kApi; }
