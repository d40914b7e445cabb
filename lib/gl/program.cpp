#include "gl/program.h"

#include <vector>

#include "core/error.h"

namespace ib::gl {

// The info log of a shader or program whose `status` is false (at least
// "failed" when the driver gives none); empty when it succeeded.
template <class GetIv, class GetLog>
static std::string failure_log(GLuint id, GLenum status, GetIv get_iv, GetLog get_log) {
    GLint ok = 0;
    get_iv(id, status, &ok);
    if (ok) return {};
    GLint len = 0;
    get_iv(id, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(size_t(std::max(len, 1)));
    get_log(id, len, nullptr, log.data());
    return log[0] ? std::string(log.data()) : std::string("failed");
}

static GLuint compile(const Functions& gl, GLenum type, const std::string& source) {
    const GLuint s = gl.CreateShader(type);
    const char* text = source.c_str();
    gl.ShaderSource(s, 1, &text, nullptr);
    gl.CompileShader(s);
    const std::string log = failure_log(s, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog);
    if (!log.empty()) {
        gl.DeleteShader(s);
        throw Error(ErrorKind::Internal, "GLSL compile error: " + log);
    }
    return s;
}

static void link(const Functions& gl, GLuint p) {
    gl.LinkProgram(p);
    const std::string log = failure_log(p, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog);
    if (!log.empty()) throw Error(ErrorKind::Internal, "GLSL link error: " + log);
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
