#include "render/image.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "core/error.h"

namespace ib {

Image::Image(int w, int h, uint8_t r, uint8_t g, uint8_t b, uint8_t a) : width(w), height(h) {
    rgba.resize(size_t(w) * size_t(h) * 4);
    for (size_t i = 0; i < rgba.size(); i += 4) {
        rgba[i] = r;
        rgba[i + 1] = g;
        rgba[i + 2] = b;
        rgba[i + 3] = a;
    }
}

std::string encode_png(const Image& image, const std::string& name) {
    std::vector<unsigned char> buffer;
    OIIO::Filesystem::IOVecOutput proxy(buffer);
    auto out = OIIO::ImageOutput::create("out.png");
    if (!out || !out->supports("ioproxy") || !out->set_ioproxy(&proxy))
        throw Error(ErrorKind::Output, FileLoc{name}, "no in-memory PNG writer: " + OIIO::geterror());
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", 6);
    if (!out->open("out.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.rgba.data()) || !out->close())
        throw Error(ErrorKind::Output, FileLoc{name}, "PNG encoding failed: " + out->geterror());
    return std::string(buffer.begin(), buffer.end());
}

Image read_image_file(const std::string& path) {
    const std::string& name = path;
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw input_error({name}, "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    Image img(spec.width, spec.height);
    std::vector<uint8_t> raw(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data()))
        throw input_error({name}, "cannot decode image: " + in->geterror());
    for (size_t p = 0; p < size_t(spec.width) * size_t(spec.height); ++p) {
        const uint8_t* s = &raw[p * size_t(spec.nchannels)];
        uint8_t* d = &img.rgba[p * 4];
        if (spec.nchannels >= 3) {
            d[0] = s[0];
            d[1] = s[1];
            d[2] = s[2];
        } else {
            d[0] = d[1] = d[2] = s[0];
        }
        d[3] = spec.nchannels == 4 ? s[3] : (spec.nchannels == 2 ? s[1] : 255);
    }
    in->close();
    return img;
}

std::string encode_gif(const std::vector<Image>& frames, int fps, const std::string& name) {
    if (frames.empty()) throw Error(ErrorKind::Internal, "no frames for a GIF");
    // OIIO's GIF writer takes a file name; write to a private temporary file.
    const std::string tmp =
        (std::filesystem::temp_directory_path() / ("inbetween-" + std::to_string(::getpid()) + "-" +
                                                   std::to_string(reinterpret_cast<uintptr_t>(&frames)) + ".gif"))
            .string();
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out) throw Error(ErrorKind::Output, FileLoc{name}, "no GIF writer: " + OIIO::geterror());
    std::vector<OIIO::ImageSpec> specs(frames.size(), OIIO::ImageSpec(frames[0].width, frames[0].height, 4, OIIO::TypeDesc::UINT8));
    for (OIIO::ImageSpec& s : specs) {
        const int rate[2] = {fps, 1};
        s.attribute("FramesPerSecond", OIIO::TypeRational, rate);
        s.attribute("oiio:Movie", 1);
        s.attribute("gif:LoopCount", 0);
    }
    bool ok = out->open(tmp, int(specs.size()), specs.data());
    for (size_t i = 0; ok && i < frames.size(); ++i) {
        if (i > 0) ok = out->open(tmp, specs[i], OIIO::ImageOutput::AppendSubimage);
        ok = ok && out->write_image(OIIO::TypeDesc::UINT8, frames[i].rgba.data());
    }
    ok = ok && out->close();
    std::string bytes;
    if (ok) {
        std::ifstream in(tmp, std::ios::binary);
        std::ostringstream ss;
        ss << in.rdbuf();
        bytes = ss.str();
    }
    std::remove(tmp.c_str());
    if (!ok || bytes.empty()) throw Error(ErrorKind::Output, FileLoc{name}, "GIF encoding failed: " + out->geterror());
    return bytes;
}

}  // namespace ib
