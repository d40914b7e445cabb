#include "density/gl/gl_density.h"

#include "core/error.h"
#include "gl/render_target.h"
#include "shaders.h"

namespace ib {

class GlCoverage final : public Coverage {
public:
    GlCoverage(GlDensityEngine& e, const std::vector<const std::vector<Vec2>*>& candidates, const std::vector<char>& eligible)
        : e_(e), count_(candidates.size()), covered_(candidates.size(), 0.0) {
        const gl::Functions& gl = e.context_.gl();
        std::vector<float> pts;
        std::vector<uint32_t> offsets;
        for (size_t i = 0; i < candidates.size(); ++i) {
            offsets.push_back(uint32_t(pts.size() / 2) | (eligible[i] ? 0x80000000u : 0u));
            for (const Vec2& p : *candidates[i]) {
                pts.push_back(float(p.x));
                pts.push_back(float(p.y));
            }
        }
        offsets.push_back(uint32_t(pts.size() / 2) | 0x80000000u);
        if (pts.empty()) pts.assign(2, 0.0f);
        gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, e.buffers_[0]);
        gl.BufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(pts.size() * sizeof(float)), pts.data(), GL_STATIC_DRAW);
        gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, e.buffers_[1]);
        gl.BufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(offsets.size() * sizeof(uint32_t)), offsets.data(), GL_STATIC_DRAW);
        gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, e.buffers_[2]);
        gl.BufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(std::max<size_t>(count_, 1) * sizeof(float)), nullptr, GL_DYNAMIC_READ);
    }

    const std::vector<double>& covered() override {
        if (!dirty_) return covered_;
        e_.flush();
        const gl::Functions& gl = e_.context_.gl();
        e_.covered_.use();
        for (GLuint b = 0; b < 3; ++b) gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, b, e_.buffers_[b]);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, e_.texture_);
        gl.Uniform1i(e_.covered_.uniform("density"), 0);
        gl.Uniform2f(e_.covered_.uniform("origin"), float(e_.grid_.origin.x), float(e_.grid_.origin.y));
        gl.Uniform1f(e_.covered_.uniform("h"), float(e_.grid_.h));
        gl.Uniform2i(e_.covered_.uniform("cells"), e_.grid_.nx, e_.grid_.ny);
        gl.Uniform1ui(e_.covered_.uniform("count"), GLuint(count_));
        gl.MemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
        gl.DispatchCompute(GLuint((count_ + 63) / 64), 1, 1);
        gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        std::vector<float> out(count_);
        gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, e_.buffers_[2]);
        if (count_) gl.GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(count_ * sizeof(float)), out.data());
        // A failed dispatch or read-back would leave stale values: refuse them.
        if (const GLenum error = gl.GetError(); error != GL_NO_ERROR)
            throw Error(ErrorKind::Internal, "OpenGL error " + std::to_string(error) + " computing covered densities");
        for (size_t i = 0; i < count_; ++i) covered_[i] = out[i];
        dirty_ = false;
        return covered_;
    }

    void subtract(const std::vector<Vec2>& stroke, double scale) override {
        e_.stamp(stroke, -scale, 0.0);
        dirty_ = true;
    }

private:
    GlDensityEngine& e_;
    size_t count_;
    std::vector<double> covered_;
    bool dirty_ = true;
};

GlDensityEngine::GlDensityEngine(gl::Context& context, const GridSpec& grid, const DensityParams& params)
    : context_(context), grid_(grid), params_(params) {
    const gl::Functions& gl = context_.gl();
    stamp_ = gl::Program(gl, shaders::kStampVert, shaders::kStampFrag);
    covered_ = gl::Program::compute(gl, shaders::kCoveredComp);
    gl::make_render_target(gl, grid.nx, grid.ny, {GL_RG32F, GL_RG, GL_FLOAT}, texture_, fbo_);  // D*, A*
    gl.GenVertexArrays(1, &vao_);
    gl.GenBuffers(1, &vbo_);
    gl.BindVertexArray(vao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
    gl.VertexAttribDivisor(0, 1);
    gl.BindVertexArray(0);
    gl.GenBuffers(3, buffers_);
    clear();
}

GlDensityEngine::~GlDensityEngine() {
    const gl::Functions& gl = context_.gl();
    gl.DeleteBuffers(3, buffers_);
    gl.DeleteBuffers(1, &vbo_);
    gl.DeleteVertexArrays(1, &vao_);
    gl.DeleteFramebuffers(1, &fbo_);
    gl.DeleteTextures(1, &texture_);
}

void GlDensityEngine::clear() {
    pending_.clear();
    const gl::Functions& gl = context_.gl();
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    const float zero[4] = {0, 0, 0, 0};
    gl.ClearBufferfv(GL_COLOR, 0, zero);
}

void GlDensityEngine::stamp(const std::vector<Vec2>& polyline, double scale, double attribute) {
    std::vector<WeightedPoint> samples;
    resample_weighted(polyline, params_.stamp_step(), samples);
    for (const WeightedPoint& s : samples)
        pending_.insert(pending_.end(), {float(s.p.x), float(s.p.y), float(s.weight * scale), float(attribute)});
}

void GlDensityEngine::flush() {
    if (pending_.empty()) return;
    const gl::Functions& gl = context_.gl();
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl.Viewport(0, 0, grid_.nx, grid_.ny);
    gl.Enable(GL_BLEND);
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFunc(GL_ONE, GL_ONE);
    stamp_.use();
    gl.Uniform2f(stamp_.uniform("origin"), float(grid_.origin.x), float(grid_.origin.y));
    gl.Uniform1f(stamp_.uniform("h"), float(grid_.h));
    gl.Uniform2f(stamp_.uniform("cells"), float(grid_.nx), float(grid_.ny));
    gl.Uniform1f(stamp_.uniform("support"), float(params_.support()));
    gl.Uniform1f(stamp_.uniform("sigma"), float(params_.sigma()));
    gl.BindVertexArray(vao_);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(pending_.size() * sizeof(float)), pending_.data(), GL_STREAM_DRAW);
    gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(pending_.size() / 4));
    gl.Disable(GL_BLEND);
    pending_.clear();
}

void GlDensityEngine::read(DensityMap& density, DensityMap& attribute) {
    flush();
    const gl::Functions& gl = context_.gl();
    std::vector<float> rg(grid_.size() * 2);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.ReadPixels(0, 0, grid_.nx, grid_.ny, GL_RG, GL_FLOAT, rg.data());
    density = DensityMap(grid_);
    attribute = DensityMap(grid_);
    for (size_t c = 0; c < grid_.size(); ++c) {
        density.value[c] = rg[2 * c];
        attribute.value[c] = rg[2 * c + 1];
    }
}

std::unique_ptr<Coverage> GlDensityEngine::coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                                    const std::vector<char>& eligible) {
    return std::make_unique<GlCoverage>(*this, candidates, eligible);
}

}  // namespace ib
