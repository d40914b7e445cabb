// GLSL programs from the embedded shader sources (shaders/, built into the
// binary by CMake), with compile and link errors as exceptions.
#pragma once

#include <string>

#include "gl/context.h"

namespace ib::gl {

class Program {
public:
    Program() = default;
    // A vertex + fragment program, or a compute program when `fragment` is empty
    // and `vertex` is a compute shader source (use Program::compute).
    Program(const Functions& gl, const std::string& vertex, const std::string& fragment);
    static Program compute(const Functions& gl, const std::string& source);
    Program(Program&& o) noexcept : gl_(o.gl_), id_(o.id_) { o.id_ = 0; }
    Program& operator=(Program&& o) noexcept;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    ~Program();

    GLuint id() const { return id_; }
    GLint uniform(const char* name) const { return gl_->GetUniformLocation(id_, name); }
    void use() const { gl_->UseProgram(id_); }

private:
    const Functions* gl_ = nullptr;
    GLuint id_ = 0;
};

}  // namespace ib::gl
