#include "gl/render_target.h"

#include "core/error.h"

namespace ib::gl {

void make_render_target(const Functions& gl, int width, int height, const TextureFormat& texel, GLuint& texture,
                        GLuint& fbo) {
    if (fbo) gl.DeleteFramebuffers(1, &fbo);
    if (texture) gl.DeleteTextures(1, &texture);
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, texel.internal_format, width, height, 0, texel.format, texel.type, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw Error(ErrorKind::Internal, "GL framebuffer incomplete");
}

}  // namespace ib::gl
