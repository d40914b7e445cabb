// GL contexts: which renderers count as software (the --backend auto rule),
// and that a context this machine opens says what it is (built only with GL).
#include <catch2/catch.hpp>

#include "app/sequence.h"
#include "core/error.h"
#include "gl/context.h"

using namespace ib;

TEST_CASE("software renderers are told from hardware ones", "[gl][context]") {
    for (const char* software : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "Mesa X11 swrast",
                                 "Software Rasterizer", "lavapipe"})
        CHECK(gl::is_software_renderer(software));
    for (const char* hardware : {"NVIDIA H100 80GB HBM3/PCIe/SSE2", "AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)",
                                 "Mesa Intel(R) UHD Graphics 620 (KBL GT2)", "Apple M2"})
        CHECK_FALSE(gl::is_software_renderer(hardware));
}

TEST_CASE("backend auto resolves to the GL backend only on a hardware renderer", "[gl][context][app]") {
    CHECK(resolve_backend(Backend::Cpu) == Backend::Cpu);
    CHECK(resolve_backend(Backend::Gl) == Backend::Gl);
    bool hardware = false;
    try {
        const auto context = gl::create_context(gl::ContextKind::EGL);
        CHECK((context->kind() == "EGL"));
        hardware = context->make_current() && !gl::is_software_renderer(context->renderer());
    } catch (const Error&) {
        // No EGL: auto must pick the CPU.
    }
    CHECK(resolve_backend(Backend::Auto) == (hardware ? Backend::Gl : Backend::Cpu));
}
