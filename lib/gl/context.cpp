#include "gl/context.h"

#include <cctype>

#include <vector>

#include "core/error.h"
#include "core/shared_library.h"

#ifdef IB_HAVE_OSMESA
#include <GL/osmesa.h>
#endif
#ifdef IB_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace ib::gl {

namespace {

template <class Loader>
bool load_functions(Functions& f, Loader&& load, std::string& missing) {
#define IB_GL_LOAD(type, name)                                        \
    f.name = reinterpret_cast<type>(load("gl" #name));                \
    if (!f.name) {                                                    \
        missing = "gl" #name;                                         \
        return false;                                                 \
    }
    IB_GL_FUNCTIONS(IB_GL_LOAD)
#undef IB_GL_LOAD
    return true;
}

#ifdef IB_HAVE_OSMESA
// OSMesa's entry points, resolved when a context is made: linking libOSMesa
// would load it (and LLVM) at every start, also for SVG-only runs.
struct OSMesaApi {
    SharedLibrary library{"OSMesa (Mesa's offscreen GL)", {"libOSMesa.so.8", "libOSMesa.so"}};
#define IB_OSMESA_ENTRY(name) decltype(&OSMesa##name) name = library.get<decltype(name)>("OSMesa" #name);
    IB_OSMESA_ENTRY(CreateContextAttribs)
    IB_OSMESA_ENTRY(MakeCurrent)
    IB_OSMESA_ENTRY(GetProcAddress)
    IB_OSMESA_ENTRY(DestroyContext)
#undef IB_OSMESA_ENTRY
};

class OSMesaGLContext final : public Context {
public:
    OSMesaGLContext() {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
        ctx_ = api_.CreateContextAttribs(attribs, nullptr);
        if (!ctx_) throw Error(ErrorKind::Internal, "OSMesa: cannot create a GL 4.5 core context");
        if (!make_current()) throw Error(ErrorKind::Internal, "OSMesa: cannot make the context current");
        std::string missing;
        const auto get = api_.GetProcAddress;
        if (!load_functions(gl_, [get](const char* n) { return reinterpret_cast<void*>(get(n)); }, missing))
            throw Error(ErrorKind::Internal, "OSMesa: missing GL function " + missing);
    }
    ~OSMesaGLContext() override {
        if (ctx_) api_.DestroyContext(ctx_);
    }
    std::string kind() const override { return "OSMesa"; }
    bool make_current() override {
        // A 1x1 buffer: all rendering goes to framebuffer objects.
        return api_.MakeCurrent(ctx_, pixel_, GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
    }

private:
    OSMesaApi api_;
    OSMesaContext ctx_ = nullptr;
    unsigned char pixel_[4] = {0, 0, 0, 0};
};
#endif

#ifdef IB_HAVE_EGL
// EGL's entry points, resolved when a context is made (as OSMesa's).
struct EglApi {
    SharedLibrary library{"EGL", {"libEGL.so.1", "libEGL.so"}};
#define IB_EGL_ENTRY(name) decltype(&egl##name) name = library.get<decltype(name)>("egl" #name);
    IB_EGL_ENTRY(GetProcAddress)
    IB_EGL_ENTRY(Initialize)
    IB_EGL_ENTRY(BindAPI)
    IB_EGL_ENTRY(ChooseConfig)
    IB_EGL_ENTRY(CreateContext)
    IB_EGL_ENTRY(MakeCurrent)
    IB_EGL_ENTRY(DestroyContext)
    IB_EGL_ENTRY(Terminate)
#undef IB_EGL_ENTRY
};

class EGLGLContext final : public Context {
public:
    EGLGLContext() {
        auto get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(api_.GetProcAddress("eglGetPlatformDisplayEXT"));
        if (get_platform_display) dpy_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (dpy_ == EGL_NO_DISPLAY) throw Error(ErrorKind::Internal, "EGL: no surfaceless display");
        EGLint major = 0, minor = 0;
        if (!api_.Initialize(dpy_, &major, &minor)) {
            dpy_ = EGL_NO_DISPLAY;
            throw Error(ErrorKind::Internal, "EGL: eglInitialize failed");
        }
        if (!api_.BindAPI(EGL_OPENGL_API)) throw Error(ErrorKind::Internal, "EGL: no desktop OpenGL");
        const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        api_.ChooseConfig(dpy_, config_attribs, &config, 1, &count);
        const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        ctx_ = api_.CreateContext(dpy_, count > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attribs);
        if (ctx_ == EGL_NO_CONTEXT) throw Error(ErrorKind::Internal, "EGL: cannot create a GL 4.5 core context");
        if (!make_current()) throw Error(ErrorKind::Internal, "EGL: cannot make the context current");
        std::string missing;
        const auto get = api_.GetProcAddress;
        if (!load_functions(gl_, [get](const char* n) { return reinterpret_cast<void*>(get(n)); }, missing))
            throw Error(ErrorKind::Internal, "EGL: missing GL function " + missing);
    }
    ~EGLGLContext() override {
        if (dpy_ != EGL_NO_DISPLAY) {
            api_.MakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (ctx_ != EGL_NO_CONTEXT) api_.DestroyContext(dpy_, ctx_);
            api_.Terminate(dpy_);
        }
    }
    std::string kind() const override { return "EGL"; }
    bool make_current() override { return api_.MakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_) == EGL_TRUE; }

private:
    EglApi api_;
    EGLDisplay dpy_ = EGL_NO_DISPLAY;
    EGLContext ctx_ = EGL_NO_CONTEXT;
};
#endif

}  // namespace

std::string Context::renderer() const {
    const GLubyte* r = gl_.GetString ? gl_.GetString(GL_RENDERER) : nullptr;
    return r ? reinterpret_cast<const char*>(r) : "unknown";
}

bool is_software_renderer(const std::string& renderer) {
    std::string r = renderer;
    for (char& c : r) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "lavapipe", "software"})
        if (r.find(name) != std::string::npos) return true;
    return false;
}

bool parse_context_kind(const std::string& s, ContextKind& kind) {
    if (s == "auto") kind = ContextKind::Auto;
    else if (s == "osmesa") kind = ContextKind::OSMesa;
    else if (s == "egl") kind = ContextKind::EGL;
    else return false;
    return true;
}

// A context of kind C, or null with why in `failures`.
template <class C>
[[maybe_unused]] static std::unique_ptr<Context> try_context(std::vector<std::string>& failures) {
    try {
        return std::make_unique<C>();
    } catch (const Error& e) {
        failures.push_back(e.what());
        return nullptr;
    }
}

std::unique_ptr<Context> create_context(ContextKind kind) {
    std::vector<std::string> failures;
    auto try_egl = [&]() -> std::unique_ptr<Context> {
#ifdef IB_HAVE_EGL
        return try_context<EGLGLContext>(failures);
#else
        failures.push_back("EGL: not built");
        return nullptr;
#endif
    };
    auto try_osmesa = [&]() -> std::unique_ptr<Context> {
#ifdef IB_HAVE_OSMESA
        return try_context<OSMesaGLContext>(failures);
#else
        failures.push_back("OSMesa: not built");
        return nullptr;
#endif
    };
    std::unique_ptr<Context> c;
    if (kind == ContextKind::EGL || kind == ContextKind::Auto) c = try_egl();
    if (!c && (kind == ContextKind::OSMesa || kind == ContextKind::Auto)) c = try_osmesa();
    if (c) return c;
    // No driver here is the machine's limit, not a bug: a Usage error, with
    // what each kind said and what still works.
    std::string what = "no OpenGL context";
    for (const std::string& f : failures) what += "; " + f;
    throw Error(ErrorKind::Usage, what + " (PNG, GIF, sheets and --backend gl need one; SVG and JSON do not)");
}

}  // namespace ib::gl
