#include "gl/program.h"

#include <vector>

#include "core/error.h"

namespace ib::gl {

static GLuint compile(const Functions& gl, GLenum type, const std::string& source) {
    const GLuint s = gl.CreateShader(type);
    const char* text = source.c_str();
    gl.ShaderSource(s, 1, &text, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        gl.GetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(size_t(std::max(len, 1)));
        gl.GetShaderInfoLog(s, len, nullptr, log.data());
        gl.DeleteShader(s);
        throw Error(ErrorKind::Internal, std::string("GLSL compile error: ") + log.data());
    }
    return s;
}

static void link(const Functions& gl, GLuint p) {
    gl.LinkProgram(p);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        gl.GetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(size_t(std::max(len, 1)));
        gl.GetProgramInfoLog(p, len, nullptr, log.data());
        throw Error(ErrorKind::Internal, std::string("GLSL link error: ") + log.data());
    }
}

Program::Program(const Functions& gl, const std::string& vertex, const std::string& fragment) : gl_(&gl) {
    const GLuint v = compile(gl, GL_VERTEX_SHADER, vertex), f = compile(gl, GL_FRAGMENT_SHADER, fragment);
    id_ = gl.CreateProgram();
    gl.AttachShader(id_, v);
    gl.AttachShader(id_, f);
    link(gl, id_);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
}

Program Program::compute(const Functions& gl, const std::string& source) {
    Program p;
    p.gl_ = &gl;
    const GLuint c = compile(gl, GL_COMPUTE_SHADER, source);
    p.id_ = gl.CreateProgram();
    gl.AttachShader(p.id_, c);
    link(gl, p.id_);
    gl.DeleteShader(c);
    return p;
}

Program& Program::operator=(Program&& o) noexcept {
    if (this != &o) {
        if (id_ && gl_) gl_->DeleteProgram(id_);
        gl_ = o.gl_;
        id_ = o.id_;
        o.id_ = 0;
    }
    return *this;
}

Program::~Program() {
    if (id_ && gl_) gl_->DeleteProgram(id_);
}

}  // namespace ib::gl
