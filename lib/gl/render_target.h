// An offscreen render target: a texture and the framebuffer drawing into it.
#pragma once

#include "gl/context.h"

namespace ib::gl {

// (Re)creates a 2-D texture of the given format with nearest filtering and a
// framebuffer object rendering into it; deletes `texture` and `fbo` first when
// they exist. Throws when the framebuffer is incomplete.
// A texture's storage: glTexImage2D's internal format, format and type.
struct TextureFormat {
    GLint internal_format;
    GLenum format, type;
};

void make_render_target(const Functions& gl, int width, int height, const TextureFormat& texel, GLuint& texture,
                        GLuint& fbo);

}  // namespace ib::gl
