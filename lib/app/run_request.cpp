#include "app/run_request.h"

#include <memory>

#include "core/error.h"
#ifdef INBETWEEN_HAVE_GL
#include "gl/context.h"
#endif

namespace ib {

std::optional<Backend> parse_backend(const std::string& name) {
    if (name == "cpu") return Backend::Cpu;
    if (name == "gl") return Backend::Gl;
    if (name == "auto") return Backend::Auto;
    return std::nullopt;
}

Backend resolve_backend(Backend requested) {
    if (requested != Backend::Auto) return requested;
#ifdef INBETWEEN_HAVE_GL
    try {
        const std::unique_ptr<gl::Context> context = gl::create_context(gl::ContextKind::EGL);
        if (context->make_current() && !gl::is_software_renderer(context->renderer())) return Backend::Gl;
    } catch (const Error&) {
        // No EGL here: the CPU.
    }
#endif
    return Backend::Cpu;
}

}  // namespace ib
