#include "render/stroke_renderer.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "gl/program.h"
#include "gl/render_target.h"
#include "shaders.h"

namespace ib {

struct StrokeRenderer::State {
    gl::Program stroke, composite;
    GLuint vao = 0, vbo = 0;
    GLuint coverage_tex = 0, coverage_fbo = 0, image_tex = 0, image_fbo = 0;
    int width = 0, height = 0;
};

StrokeRenderer::StrokeRenderer(gl::Context& context) : context_(context), state_(std::make_unique<State>()) {
    const gl::Functions& gl = context_.gl();
    state_->stroke = gl::Program(gl, shaders::kStrokeVert, shaders::kStrokeFrag);
    state_->composite = gl::Program(gl, shaders::kCompositeVert, shaders::kCompositeFrag);
    gl.GenVertexArrays(1, &state_->vao);
    gl.GenBuffers(1, &state_->vbo);
    gl.BindVertexArray(state_->vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, state_->vbo);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.VertexAttribDivisor(0, 1);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(4 * sizeof(float)));
    gl.VertexAttribDivisor(1, 1);
    gl.BindVertexArray(0);
}

StrokeRenderer::~StrokeRenderer() {
    const gl::Functions& gl = context_.gl();
    State& s = *state_;
    if (s.coverage_fbo) gl.DeleteFramebuffers(1, &s.coverage_fbo);
    if (s.image_fbo) gl.DeleteFramebuffers(1, &s.image_fbo);
    if (s.coverage_tex) gl.DeleteTextures(1, &s.coverage_tex);
    if (s.image_tex) gl.DeleteTextures(1, &s.image_tex);
    if (s.vbo) gl.DeleteBuffers(1, &s.vbo);
    if (s.vao) gl.DeleteVertexArrays(1, &s.vao);
}

Image StrokeRenderer::render(const Drawing& drawing, const RenderOptions& options) {
    return render({RenderPass{&drawing, std::nullopt, 1.0}}, drawing.width, drawing.height, options);
}

Image StrokeRenderer::render(const std::vector<RenderPass>& passes, double width, double height,
                             const RenderOptions& options) {
    const gl::Functions& gl = context_.gl();
    State& s = *state_;
    const int W = std::max(1, int(std::lround(width * options.scale)));
    const int H = std::max(1, int(std::lround(height * options.scale)));
    if (W > 16384 || H > 16384) throw Error(ErrorKind::Usage, "image larger than 16384 px: lower --scale");
    if (W != s.width || H != s.height) {
        gl::make_render_target(gl, W, H, {GL_R8, GL_RED, GL_UNSIGNED_BYTE}, s.coverage_tex, s.coverage_fbo);
        gl::make_render_target(gl, W, H, {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE}, s.image_tex, s.image_fbo);
        s.width = W;
        s.height = H;
    }
    gl.Viewport(0, 0, W, H);
    gl.BindFramebuffer(GL_FRAMEBUFFER, s.image_fbo);
    const Color& bg = options.background;
    const float ba = bg.a / 255.0f;
    gl.ClearColor(bg.r / 255.0f * ba, bg.g / 255.0f * ba, bg.b / 255.0f * ba, ba);  // premultiplied
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Enable(GL_BLEND);
    gl.Enable(GL_SCISSOR_TEST);
    for (const RenderPass& pass : passes)
        for (const Layer& layer : pass.drawing->layers)
            for (const Stroke& st : layer.strokes) draw_stroke(st, pass, options.scale, W, H);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_BLEND);
    return read_image(W, H);
}

Image StrokeRenderer::read_image(int W, int H) {
    const gl::Functions& gl = context_.gl();
    State& s = *state_;
    Image img(W, H);
    gl.BindFramebuffer(GL_FRAMEBUFFER, s.image_fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    // Premultiplied -> straight alpha for PNG.
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        const int a = img.rgba[i + 3];
        if (a == 0 || a == 255) continue;
        for (int c = 0; c < 3; ++c) img.rgba[i + size_t(c)] = uint8_t(std::min(255, (img.rgba[i + size_t(c)] * 255 + a / 2) / a));
    }
    if (gl.GetError() != GL_NO_ERROR) throw Error(ErrorKind::Internal, "OpenGL error while rendering");
    return img;
}

void StrokeRenderer::draw_stroke(const Stroke& st, const RenderPass& pass, double k, int W, int H) {
    if (st.points.empty()) return;
    const gl::Functions& gl = context_.gl();
    State& s = *state_;
    std::vector<float> segments;
    BBox box;
    double rmax = 0;
    for (size_t i = 0; i + 1 < std::max<size_t>(st.size(), 2); ++i) {
        const size_t j = std::min(i + 1, st.size() - 1);
        const double r0 = 0.5 * st.width(i) * pass.width_scale * k, r1 = 0.5 * st.width(j) * pass.width_scale * k;
        const Vec2 a = st.points[i] * k, b = st.points[j] * k;
        segments.insert(segments.end(), {float(a.x), float(a.y), float(b.x), float(b.y), float(r0), float(r1)});
        box.add(a);
        box.add(b);
        rmax = std::max({rmax, r0, r1});
    }
    if (!(rmax > 0)) return;
    const int x0 = std::clamp(int(std::floor(box.lo.x - rmax - 2)), 0, W);
    const int y0 = std::clamp(int(std::floor(box.lo.y - rmax - 2)), 0, H);
    const int x1 = std::clamp(int(std::ceil(box.hi.x + rmax + 2)), 0, W);
    const int y1 = std::clamp(int(std::ceil(box.hi.y + rmax + 2)), 0, H);
    if (x1 <= x0 || y1 <= y0) return;
    gl.Scissor(x0, y0, x1 - x0, y1 - y0);
    // 1. The stroke's coverage: max over its segments.
    gl.BindFramebuffer(GL_FRAMEBUFFER, s.coverage_fbo);
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.BlendEquation(GL_MAX);
    gl.BlendFunc(GL_ONE, GL_ONE);
    s.stroke.use();
    gl.Uniform2f(s.stroke.uniform("viewport"), float(W), float(H));
    gl.BindVertexArray(s.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, s.vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(segments.size() * sizeof(float)), segments.data(), GL_STREAM_DRAW);
    gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(segments.size() / 6));
    // 2. Composited over the image in the stroke's colour.
    gl.BindFramebuffer(GL_FRAMEBUFFER, s.image_fbo);
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    s.composite.use();
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, s.coverage_tex);
    gl.Uniform1i(s.composite.uniform("coverage"), 0);
    gl.Uniform2f(s.composite.uniform("viewport"), float(W), float(H));
    gl.Uniform4f(s.composite.uniform("rect"), float(x0), float(y0), float(x1), float(y1));
    const Color c = pass.color ? *pass.color : st.color;
    gl.Uniform4f(s.composite.uniform("color"), c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
    gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

}  // namespace ib
