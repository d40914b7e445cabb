// Draws strokes into 8-bit RGBA images with OpenGL: anti-aliased capsules
// with per-point width (thickness x pressure) and round caps and joins, each
// stroke composited "over" the image in its colour.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "geom/stroke.h"
#include "gl/context.h"
#include "render/image.h"

namespace ib {

struct RenderOptions {
    double scale = 1.0;                       // image = canvas x scale
    Color background{255, 255, 255, 255};     // alpha 0: transparent
};

// One drawing of a picture, optionally with every stroke in another colour
// and widths scaled (onion skins, previews).
struct RenderPass {
    const Drawing* drawing = nullptr;
    std::optional<Color> color;
    double width_scale = 1.0;
};

class StrokeRenderer {
public:
    explicit StrokeRenderer(gl::Context& context);
    ~StrokeRenderer();
    StrokeRenderer(const StrokeRenderer&) = delete;
    StrokeRenderer& operator=(const StrokeRenderer&) = delete;

    Image render(const Drawing& drawing, const RenderOptions& options);
    // Passes drawn in order on one image of size canvas x scale.
    Image render(const std::vector<RenderPass>& passes, double width, double height, const RenderOptions& options);

private:
    struct State;
    // One stroke: its coverage (max over its capsules), then composited over
    // the image in its colour, both within its scissor box.
    void draw_stroke(const Stroke& stroke, const RenderPass& pass, double scale, int width, int height);
    // The image as straight-alpha RGBA.
    Image read_image(int width, int height);
    gl::Context& context_;
    std::unique_ptr<State> state_;
};

}  // namespace ib
