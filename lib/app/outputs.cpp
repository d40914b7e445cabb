#include "app/outputs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include <sys/stat.h>

#include "io/drawing_json.h"
#include "io/svg_writer.h"
#include "core/error.h"
#ifdef INBETWEEN_HAVE_GL
#include "gl/context.h"
#include "render/image_codec.h"
#include "render/stroke_renderer.h"
#endif

namespace ib {

namespace fs = std::filesystem;

bool shows_key(const FrameInfo& info) {
    for (const LayerFrameInfo& l : info.layers)
        if (l.is_key) return true;
    return false;
}

#ifdef INBETWEEN_HAVE_GL
namespace {

// The keys around frame f in each layer (the last key at or before f, and the
// first at or after it), as one drawing: the onion skin of frame f.
Drawing onion_keys(const Scene& scene, long f) {
    Drawing d;
    d.width = scene.width;
    d.height = scene.height;
    for (const LayerTrack& t : scene.layers) {
        Layer l;
        for (size_t k = 0; k < t.keys.size(); ++k) {
            const bool before = t.keys[k].frame <= f && (k + 1 == t.keys.size() || t.keys[k + 1].frame > f);
            const bool after = t.keys[k].frame >= f && (k == 0 || t.keys[k - 1].frame < f);
            if (before || after) l.strokes.insert(l.strokes.end(), t.keys[k].strokes.begin(), t.keys[k].strokes.end());
        }
        d.layers.push_back(std::move(l));
    }
    return d;
}

// The onion-skin contact sheet of `count` frames, filled a thumbnail at a
// time: about 320 px wide, 6 per row, 8 px apart (paper Fig. 1).
class ContactSheet {
public:
    ContactSheet(const Scene& scene, size_t count) : scene_(scene) {
        scale_ = std::min(1.0, 320.0 / scene.width);
        tw_ = std::max(1, int(std::lround(scene.width * scale_)));
        th_ = std::max(1, int(std::lround(scene.height * scale_)));
        columns_ = int(std::min<size_t>(6, count));
        const int rows = int((count + size_t(columns_) - 1) / size_t(columns_));
        sheet_ = Image(columns_ * tw_ + (columns_ + 1) * kGap, rows * th_ + (rows + 1) * kGap, 255, 255, 255, 255);
    }

    void add(StrokeRenderer& renderer, const OutputFrame& frame) {
        const Drawing keys = onion_keys(scene_, frame.info.frame);
        const std::vector<RenderPass> passes = {{&keys, Color{200, 200, 200, 255}, 1.0},
                                                {&frame.drawing, Color{0, 0, 0, 255}, 1.0}};
        RenderOptions ro;
        ro.scale = scale_;
        const Image thumb = renderer.render(passes, scene_.width, scene_.height, ro);
        const int x0 = kGap + (added_ % columns_) * (tw_ + kGap), y0 = kGap + (added_ / columns_) * (th_ + kGap);
        ++added_;
        for (int y = 0; y < th_; ++y)
            for (int x = 0; x < tw_; ++x) std::copy_n(thumb.pixel(x, y), 4, sheet_.pixel(x0 + x, y0 + y));
        // A thin frame around each thumbnail.
        for (int x = -1; x <= tw_; ++x)
            for (int y : {y0 - 1, y0 + th_}) std::fill_n(sheet_.pixel(x0 + x, y), 3, uint8_t(225));
        for (int y = -1; y <= th_; ++y)
            for (int x : {x0 - 1, x0 + tw_}) std::fill_n(sheet_.pixel(x, y0 + y), 3, uint8_t(225));
    }

    bool empty() const { return added_ == 0; }
    const Image& image() const { return sheet_; }

private:
    static constexpr int kGap = 8;
    const Scene& scene_;
    double scale_ = 1;
    int tw_ = 1, th_ = 1, columns_ = 1, added_ = 0;
    Image sheet_;
};

}  // namespace

// What PNG, GIF and sheet output need, made once per run.
struct FrameFiles::Raster {
    std::unique_ptr<gl::Context> context;
    std::unique_ptr<StrokeRenderer> renderer;
    ImageCodec codec;
    RenderOptions options;
    std::unique_ptr<GifEncoder> gif;
    std::unique_ptr<ContactSheet> sheet;

    Raster(const Scene& scene, const RunRequest& request) {
        const OutputOptions& o = scene.output;
        gl::ContextKind kind = gl::ContextKind::Auto;
        gl::parse_context_kind(request.gl, kind);
        context = gl::create_context(kind);
        renderer = std::make_unique<StrokeRenderer>(*context);
        options.scale = o.scale;
        if (o.transparent) options.background = Color{255, 255, 255, 0};
        if (o.gif_fps > 0) gif = std::make_unique<GifEncoder>(codec, o.gif_fps, gif_path(o));
        if (o.sheet) sheet = std::make_unique<ContactSheet>(scene, std::max<size_t>(1, size_t(frames_to_make(scene, request).count())));
    }
    static std::string gif_path(const OutputOptions& o) { return (fs::path(o.directory) / (o.name + ".gif")).string(); }
};
#else
struct FrameFiles::Raster {};
#endif

FrameFiles::FrameFiles(const Scene& scene, const RunRequest& request, FileSink sink)
    : scene_(scene), frames_(frames_to_make(scene, request)), sink_(std::move(sink)) {
    const OutputOptions& o = scene.output;
    if (!(o.png || o.sheet || o.gif_fps > 0)) return;
#ifdef INBETWEEN_HAVE_GL
    raster_ = std::make_unique<Raster>(scene, request);
#else
    throw Error(ErrorKind::Usage, "PNG, GIF and contact-sheet outputs need the GL backend, which this build does not have");
#endif
}

FrameFiles::~FrameFiles() = default;

void FrameFiles::add(const OutputFrame& f) {
    const OutputOptions& o = scene_.output;
    if (!frames_.contains(f.info.frame)) return;
    const fs::path dir = o.directory;
    const long max_frame = scene_.last_frame;
    const FrameNaming naming = frame_naming(o);
    if (o.svg || o.html) {
        std::string svg = drawing_to_svg(f.drawing, f.info);
        if (o.html)
            book_.frames.push_back(
                {f.info.frame, shows_key(f.info), o.svg ? svg : std::move(svg), "", "", "", f.review.text(), ""});
        if (o.svg) sink_((dir / naming.file_name(f.info.frame, max_frame, "svg")).string(), std::move(svg));
    }
    if (o.json)
        sink_((dir / naming.file_name(f.info.frame, max_frame, "json")).string(), drawing_to_json(f.drawing, &f.info));
#ifdef INBETWEEN_HAVE_GL
    if (!raster_) return;
    Raster& r = *raster_;
    if (!r.context->make_current()) throw Error(ErrorKind::Internal, "cannot make the output GL context current");
    if (o.png || r.gif) {
        const Image image = r.renderer->render(f.drawing, r.options);
        if (o.png) {
            const std::string path = (dir / naming.file_name(f.info.frame, max_frame, "png")).string();
            sink_(path, r.codec.encode_png(image, path));
        }
        if (r.gif) r.gif->add(image);
    }
    if (r.sheet) r.sheet->add(*r.renderer, f);
#endif
}

void FrameFiles::finish() {
    const OutputOptions& o = scene_.output;
    if (o.html) {
        book_.title = o.name + ": " + std::to_string(book_.frames.size()) + " frames";
        sink_((fs::path(o.directory) / (o.name + ".html")).string(), flipbook_html(book_));
        book_.frames.clear();
    }
#ifdef INBETWEEN_HAVE_GL
    if (!raster_) return;
    Raster& r = *raster_;
    if (r.gif && frames_.count() > 0) sink_(Raster::gif_path(o), r.gif->finish());
    if (r.sheet && !r.sheet->empty()) {
        const std::string path = (fs::path(o.directory) / (o.name + "_sheet.png")).string();
        sink_(path, r.codec.encode_png(r.sheet->image(), path));
    }
#endif
}

OutputFolder::OutputFolder(std::string directory, std::vector<std::string> inputs)
    : directory_(std::move(directory)), inputs_(std::move(inputs)) {
    std::error_code ec;
    existed_ = fs::exists(directory_, ec);
}

OutputFolder::~OutputFolder() {
    if (committed_) return;
    staged_.rollback();
    std::error_code ec;
    if (made_ && !existed_) fs::remove(directory_, ec);  // only when we made it and it is empty
}

void OutputFolder::write(const std::string& path, const std::string& content) {
    inputs_.refuse(path);
    if (!made_) {
        make_directories(directory_);
        made_ = true;
    }
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) make_directories(parent.string());  // e.g. a report beside the frames
    staged_.write(path, content);
}

void OutputFolder::own_frames(const FrameNaming& naming, const FrameSet& frames) {
    owned_ = OwnedFrames{naming, frames};
}

std::vector<std::string> OutputFolder::commit() {
    if (!made_) make_directories(directory_);  // a run with no files still leaves its folder
    made_ = true;
    staged_.commit();
    committed_ = true;
    remove_stale_frames();
    remove_stale_temporaries(directory_);
    return staged_.written();
}


void OutputFolder::remove_stale_frames() const {
    if (!owned_) return;
    std::set<std::string> written;
    for (const std::string& p : staged_.written()) written.insert(fs::path(p).filename().string());
    std::error_code ec;
    fs::directory_iterator it(directory_, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
        const std::string file = it->path().filename().string();
        const std::optional<long> frame = owned_->naming.frame_of(file);
        if (!frame || !owned_->frames.contains(*frame) || written.count(file)) continue;
        if (!it->is_regular_file(ec) || fs::is_symlink(it->symlink_status(ec))) continue;
        std::error_code rm;
        if (!fs::remove(it->path(), rm) && rm)
            throw Error(ErrorKind::Output, FileLoc{it->path().string()},
                        "cannot remove this stale frame of an earlier run: " + rm.message());
    }
}

std::vector<std::string> write_outputs(const std::string& directory,
                                       const std::vector<std::pair<std::string, std::string>>& files) {
    OutputFolder folder(directory, {});
    for (const auto& [path, content] : files) folder.write(path, content);
    return folder.commit();
}

InputFiles::InputFiles(const std::vector<std::string>& paths) {
    for (const std::string& p : paths) {
        struct stat st;
        if (::stat(p.c_str(), &st) == 0) files_.emplace(std::make_pair(st.st_dev, st.st_ino), p);
    }
}

const std::string* InputFiles::find(const std::string& path) const {
    struct stat st;
    if (files_.empty() || ::stat(path.c_str(), &st) != 0) return nullptr;
    const auto it = files_.find({st.st_dev, st.st_ino});
    return it == files_.end() ? nullptr : &it->second;
}

void InputFiles::refuse(const std::string& path) const {
    if (const std::string* in = find(path))
        throw Error(ErrorKind::Usage, FileLoc{path}, "this output would overwrite the input " + *in);
}

void refuse_overwriting_inputs(const std::vector<std::pair<std::string, std::string>>& files,
                               const std::vector<std::string>& inputs) {
    const InputFiles in(inputs);
    for (const auto& f : files) in.refuse(f.first);
}

std::vector<std::string> scene_inputs(const Scene& scene) {
    std::vector<std::string> paths;
    for (const LayerTrack& t : scene.layers)
        for (const LayerKey& k : t.keys)
            if (!k.file.empty() && std::find(paths.begin(), paths.end(), k.file) == paths.end()) paths.push_back(k.file);
    for (const LayerTrack& t : scene.layers)
        for (const IntervalSpec& iv : t.intervals)
            if (!iv.lattice_source.empty() &&
                std::find(paths.begin(), paths.end(), iv.lattice_source) == paths.end())
                paths.push_back(iv.lattice_source);
    return paths;
}

}  // namespace ib
