// GL programs and render targets on whatever context this machine opens
// (built only with GL; skipped when no context opens).
#include <catch2/catch.hpp>

#include "gl/context.h"
#include "gl/functions.h"
#include "gl/program.h"
#include "gl/render_target.h"
#include "support.h"

using namespace ib;

namespace {

std::unique_ptr<gl::Context> open_context() {
    try {
        auto context = gl::create_context(gl::ContextKind::Auto);
        if (context->make_current()) return context;
    } catch (const Error&) {
    }
    return nullptr;
}

}  // namespace

TEST_CASE("GLSL programs compile, and their errors carry the compiler's log", "[gl][program]") {
    const auto context = open_context();
    if (!context) return test::skip("no GL context opens here");
    const gl::Functions& f = context->gl();
    const gl::Program ok = gl::Program::compute(f, "#version 450 core\nlayout(local_size_x = 1) in;\nvoid main() {}\n");
    CHECK(ok.id() != 0);
    try {
        gl::Program::compute(f, "#version 450 core\nvoid main() { undeclared = 1; }\n");
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.kind() == ErrorKind::Internal);
        CHECK_THAT(std::string(e.what()), Catch::StartsWith("GLSL compile error: "));
    }
}

TEST_CASE("a render target holds what is cleared into it", "[gl][program]") {
    const auto context = open_context();
    if (!context) return test::skip("no GL context opens here");
    const gl::Functions& f = context->gl();
    GLuint texture = 0, fbo = 0;
    gl::make_render_target(f, 4, 3, {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE}, texture, fbo);
    CHECK(texture != 0);
    CHECK(fbo != 0);
    f.Viewport(0, 0, 4, 3);
    f.ClearColor(1.0f, 0.0f, 0.5f, 1.0f);
    f.Clear(GL_COLOR_BUFFER_BIT);
    std::vector<unsigned char> pixels(4 * 3 * 4, 0);
    f.ReadPixels(0, 0, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    for (size_t i = 0; i < pixels.size(); i += 4) {
        CHECK(int(pixels[i]) == 255);
        CHECK(int(pixels[i + 1]) == 0);
        CHECK(std::abs(int(pixels[i + 2]) - 128) <= 1);
    }
    f.DeleteFramebuffers(1, &fbo);
    f.DeleteTextures(1, &texture);
}
