// The GL backend of the density work (paper Sec. 3.2-3.3): stamps rendered
// with additive blending into an RG32F texture (D*, A*), covered densities of
// all candidates by a compute shader, read back as the algorithm needs them
// (once per pick for Algorithm 1, once per batch for Algorithm 2).
#pragma once

#include <memory>

#include "density/density_engine.h"
#include "gl/context.h"
#include "gl/program.h"

namespace ib {

class GlDensityEngine final : public DensityEngine {
public:
    // The context must stay current on the calling thread while the engine is used.
    GlDensityEngine(gl::Context& context, const GridSpec& grid, const DensityParams& params);
    ~GlDensityEngine() override;
    GlDensityEngine(const GlDensityEngine&) = delete;
    GlDensityEngine& operator=(const GlDensityEngine&) = delete;

    const GridSpec& grid() const override { return grid_; }
    void clear() override;
    void stamp(const std::vector<Vec2>& polyline, double scale, double attribute) override;
    void read(DensityMap& density, DensityMap& attribute) override;
    std::unique_ptr<Coverage> coverage(const std::vector<const std::vector<Vec2>*>& candidates,
                                       const std::vector<char>& eligible) override;

    // Draws queued stamps (they are batched until something reads the maps).
    void flush();

private:
    friend class GlCoverage;
    gl::Context& context_;
    GridSpec grid_;
    DensityParams params_;
    gl::Program stamp_, covered_;
    GLuint texture_ = 0, fbo_ = 0, vao_ = 0, vbo_ = 0;
    GLuint buffers_[3] = {0, 0, 0};
    std::vector<float> pending_;  // queued samples: x, y, weight, attribute
};

}  // namespace ib
