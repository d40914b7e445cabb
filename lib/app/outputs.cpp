#include "app/outputs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "io/atomic_file.h"
#include "io/svg_writer.h"
#include "core/error.h"
#ifdef INBETWEEN_HAVE_GL
#include "gl/context.h"
#include "render/stroke_renderer.h"
#endif

namespace ib {

namespace fs = std::filesystem;

std::string frame_file_name(const OutputOptions& o, long frame, long max_frame, const std::string& extension) {
    const int digits = std::max<int>(4, int(std::to_string(max_frame).size()));
    std::string n = std::to_string(frame);
    if (int(n.size()) < digits) n.insert(0, size_t(digits) - n.size(), '0');
    return o.name + "_" + n + "." + extension;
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

}  // namespace

Image contact_sheet(StrokeRenderer& renderer, const Scene& scene, const std::vector<const OutputFrame*>& frames) {
    // Thumbnails about 320 px wide, 6 per row, 8 px apart: keys in light grey,
    // each frame in black over its surrounding keys (paper Fig. 1).
    const double s = std::min(1.0, 320.0 / scene.width);
    const int tw = std::max(1, int(std::lround(scene.width * s))), th = std::max(1, int(std::lround(scene.height * s)));
    const int columns = int(std::min<size_t>(6, frames.size())), gap = 8;
    const int rows = int((frames.size() + size_t(columns) - 1) / size_t(columns));
    Image sheet(columns * tw + (columns + 1) * gap, rows * th + (rows + 1) * gap, 255, 255, 255, 255);
    RenderOptions ro;
    ro.scale = s;
    for (size_t i = 0; i < frames.size(); ++i) {
        const Drawing keys = onion_keys(scene, frames[i]->info.frame);
        std::vector<RenderPass> passes = {{&keys, Color{200, 200, 200, 255}, 1.0},
                                          {&frames[i]->drawing, Color{0, 0, 0, 255}, 1.0}};
        const Image thumb = renderer.render(passes, scene.width, scene.height, ro);
        const int x0 = gap + int(i % size_t(columns)) * (tw + gap), y0 = gap + int(i / size_t(columns)) * (th + gap);
        for (int y = 0; y < th; ++y)
            for (int x = 0; x < tw; ++x) std::copy_n(thumb.pixel(x, y), 4, sheet.pixel(x0 + x, y0 + y));
        // A thin frame around each thumbnail.
        for (int x = -1; x <= tw; ++x)
            for (int y : {y0 - 1, y0 + th}) std::fill_n(sheet.pixel(x0 + x, y), 3, uint8_t(225));
        for (int y = -1; y <= th; ++y)
            for (int x : {x0 - 1, x0 + tw}) std::fill_n(sheet.pixel(x, y0 + y), 3, uint8_t(225));
    }
    return sheet;
}
#endif

std::vector<std::pair<std::string, std::string>> render_outputs(const Scene& scene, const SequenceResult& result) {
    std::vector<std::pair<std::string, std::string>> files;
    const OutputOptions& o = scene.output;
    const long max_frame = scene.last_frame;
    for (const OutputFrame& f : result.frames) {
        if (f.info.frame < o.first_frame || f.info.frame > o.last_frame) continue;
        const fs::path dir = o.directory;
        if (o.svg)
            files.emplace_back((dir / frame_file_name(o, f.info.frame, max_frame, "svg")).string(),
                               write_drawing_svg(f.drawing, f.info));
        if (o.json)
            files.emplace_back((dir / frame_file_name(o, f.info.frame, max_frame, "json")).string(),
                               write_drawing_json(f.drawing, &f.info));
    }
    if (o.png || o.sheet || o.gif_fps > 0) {
#ifdef INBETWEEN_HAVE_GL
        gl::ContextKind kind = gl::ContextKind::Auto;
        gl::parse_context_kind(o.gl, kind);
        const std::unique_ptr<gl::Context> context = gl::create_context(kind);
        StrokeRenderer renderer(*context);
        RenderOptions ro;
        ro.scale = o.scale;
        if (o.transparent) ro.background = Color{255, 255, 255, 0};
        std::vector<const OutputFrame*> shown;
        for (const OutputFrame& f : result.frames)
            if (f.info.frame >= o.first_frame && f.info.frame <= o.last_frame) shown.push_back(&f);
        std::vector<Image> gif_frames;
        for (const OutputFrame* f : shown) {
            if (o.png) {
                const std::string path = (fs::path(o.directory) / frame_file_name(o, f->info.frame, max_frame, "png")).string();
                files.emplace_back(path, encode_png(renderer.render(f->drawing, ro), path));
            }
            if (o.gif_fps > 0) gif_frames.push_back(renderer.render(f->drawing, ro));
        }
        if (o.gif_fps > 0 && !gif_frames.empty()) {
            const std::string path = (fs::path(o.directory) / (o.name + ".gif")).string();
            files.emplace_back(path, encode_gif(gif_frames, o.gif_fps, path));
        }
        if (o.sheet && !shown.empty()) {
            const std::string path = (fs::path(o.directory) / (o.name + "_sheet.png")).string();
            files.emplace_back(path, encode_png(contact_sheet(renderer, scene, shown), path));
        }
#else
        throw Error(ErrorKind::Usage, "PNG, GIF and contact-sheet outputs need the GL backend, which this build does not have");
#endif
    }
    return files;
}

std::vector<std::string> write_outputs(const std::string& directory,
                                       const std::vector<std::pair<std::string, std::string>>& files) {
    std::error_code ec;
    const bool existed = fs::exists(directory, ec);
    OutputSet out;
    try {
        make_directories(directory);
        for (const auto& [path, content] : files) {
            const fs::path parent = fs::path(path).parent_path();
            if (!parent.empty()) make_directories(parent.string());  // e.g. a report beside the frames
            out.write(path, content);
        }
    } catch (...) {
        out.rollback();
        if (!existed) fs::remove(directory, ec);  // only when we created it and it is empty
        throw;
    }
    out.commit();
    return out.written();
}

void refuse_overwriting_inputs(const std::vector<std::pair<std::string, std::string>>& files,
                               const std::vector<std::string>& inputs) {
    for (const auto& f : files) {
        std::error_code ec;
        if (!fs::exists(f.first, ec)) continue;
        for (const std::string& in : inputs)
            if (fs::equivalent(f.first, in, ec))
                throw Error(ErrorKind::Usage, FileLoc{f.first}, "this output would overwrite the input " + in);
    }
}

std::vector<std::string> scene_inputs(const Scene& scene) {
    std::vector<std::string> paths;
    std::error_code ec;
    for (const LayerTrack& t : scene.layers)
        for (const LayerKey& k : t.keys) {
            std::string p = k.source;
            const size_t colon = p.rfind(':');
            if (!fs::exists(p, ec) && colon != std::string::npos) p.resize(colon);
            if (std::find(paths.begin(), paths.end(), p) == paths.end()) paths.push_back(p);
        }
    return paths;
}

}  // namespace ib
