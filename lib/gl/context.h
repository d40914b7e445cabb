// An offscreen OpenGL 4.5 core context: OSMesa (Mesa's software renderer,
// removed in Mesa 25.1) or EGL on the surfaceless platform (also reaches a
// GPU driver). Rendering goes to framebuffer objects; nothing is shown.
#pragma once

#include <memory>
#include <string>

#include "gl/functions.h"

namespace ib::gl {

enum class ContextKind { Auto, OSMesa, EGL };

class Context {
public:
    virtual ~Context() = default;
    // "OSMesa" or "EGL", and the GL renderer string.
    virtual std::string kind() const = 0;
    std::string renderer() const;
    // Makes the context current on the calling thread (a context is used by
    // one thread at a time).
    virtual bool make_current() = 0;
    const Functions& gl() const { return gl_; }

protected:
    Functions gl_;
};

// Creates a context of the given kind; Auto tries EGL, then OSMesa (whichever
// was built). Throws an Error (kind Internal... Usage when the kind is not
// available in this build) with what failed.
std::unique_ptr<Context> create_context(ContextKind kind);

// "auto" | "osmesa" | "egl".
bool parse_context_kind(const std::string& s, ContextKind& kind);

// Whether a GL renderer string names a software rasterizer (Mesa's
// llvmpipe, softpipe, swrast, lavapipe, or one calling itself "software").
bool is_software_renderer(const std::string& renderer);

}  // namespace ib::gl
