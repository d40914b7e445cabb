#include "render/image_codec.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/error.h"

namespace ib {

namespace fs = std::filesystem;

namespace {

constexpr const char* kModuleName = "inbetween_oiio.so";

using ImageCodecEntry = const ImageCodecApi* (*)();

}  // namespace

std::vector<std::string> image_codec_candidates() {
    std::vector<std::string> c;
    if (const char* dir = std::getenv("INBETWEEN_MODULE_DIR"); dir && *dir) return {(fs::path(dir) / kModuleName).string()};
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        c.push_back((exe.parent_path() / kModuleName).string());
        c.push_back((exe.parent_path().parent_path() / "lib" / "inbetween" / kModuleName).string());
    }
#ifdef IB_MODULE_BUILD_DIR
    c.push_back((fs::path(IB_MODULE_BUILD_DIR) / kModuleName).string());
#endif
    return c;
}

ImageCodec::ImageCodec()
    : module_("the image module " + std::string(kModuleName) + " (PNG, GIF and sheet output)", image_codec_candidates()) {
    api_ = module_.get<ImageCodecEntry>("inbetween_image_codec")();
    if (!api_ || api_->version != kImageCodecApiVersion)
        throw Error(ErrorKind::Usage, module_.path() + " is from another version of inbetween");
}

std::string ImageCodec::encode_png(const Image& image, const std::string& name) const {
    std::string bytes;
    const std::string failure = api_->encode_png(image, bytes);
    if (!failure.empty()) throw Error(ErrorKind::Output, FileLoc{name}, "PNG encoding failed: " + failure);
    return bytes;
}

Image ImageCodec::read_image(const std::string& path) const {
    Image image;
    const std::string failure = api_->read_image(path, image);
    if (!failure.empty()) throw input_error({path}, failure);
    return image;
}

GifEncoder::GifEncoder(const ImageCodec& codec, int fps, std::string name)
    : codec_(codec), fps_(fps), name_(std::move(name)) {}

GifEncoder::~GifEncoder() {
    if (gif_) codec_.api().gif_close(gif_);
    if (!temporary_.empty()) std::remove(temporary_.c_str());
}

void GifEncoder::add(const Image& frame) {
    if (!gif_) {
        // OIIO's GIF writer takes a file name: a private temporary file,
        // made by mkstemps, which replaces the six X with a unique suffix
        // (the 4 kept characters are ".gif").
        std::string pattern = (fs::temp_directory_path() / "inbetween-XXXXXX.gif").string();
        const int fd = ::mkstemps(pattern.data(), 4);
        if (fd < 0) throw Error(ErrorKind::Output, FileLoc{name_}, "cannot make a temporary file for the GIF");
        ::close(fd);
        temporary_ = pattern;
        width_ = frame.width;
        height_ = frame.height;
        const std::string failure = codec_.api().gif_open(temporary_, width_, height_, fps_, gif_);
        if (!failure.empty()) throw Error(ErrorKind::Output, FileLoc{name_}, "GIF encoding failed: " + failure);
    }
    if (frame.width != width_ || frame.height != height_)
        throw Error(ErrorKind::Internal, "GIF frames of different sizes");
    const std::string failure = codec_.api().gif_add(gif_, frame);
    if (!failure.empty()) throw Error(ErrorKind::Output, FileLoc{name_}, "GIF encoding failed: " + failure);
}

std::string GifEncoder::finish() {
    if (!gif_) throw Error(ErrorKind::Internal, "no frames for a GIF");
    const std::string failure = codec_.api().gif_close(gif_);
    gif_ = nullptr;
    std::ifstream in(temporary_, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!failure.empty() || bytes.str().empty())
        throw Error(ErrorKind::Output, FileLoc{name_}, "GIF encoding failed: " + failure);
    return bytes.str();
}

}  // namespace ib
