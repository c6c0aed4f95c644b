#include "render/program.h"

#include <vector>

#include "render/context.h"
#include "render/shader_contract.h"

namespace geofig::render {

namespace {

std::string shader_log(const GlApi& gl, GLuint shader) {
  GLint n = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &n);
  std::vector<char> log(size_t(std::max(n, 1)));
  gl.GetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
  return log.data();
}

GlObject compile(const GlApi& gl, const char* program_name, GLenum stage, const char* common, const char* body) {
  GlObject shader(gl, GlKind::shader, gl.CreateShader(stage));
  const char* parts[] = {"#version 450 core\n", shader_contract_glsl().c_str(), common, "\n#line 1\n", body};
  gl.ShaderSource(shader.id(), 5, parts, nullptr);
  gl.CompileShader(shader.id());
  GLint ok = 0;
  gl.GetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    throw RenderError(std::string("shader ") + program_name + (stage == GL_VERTEX_SHADER ? ".vert" : ".frag") +
                      " does not compile: " + shader_log(gl, shader.id()));
  }
  return shader;
}

}  // namespace

Program::Program(const GlApi& gl, const char* name, const char* vertex, const char* fragment, const char* common)
    : gl_(&gl), program_(gl, GlKind::program, gl.CreateProgram()), name_(name) {
  GlObject vs = compile(gl, name, GL_VERTEX_SHADER, "", vertex);
  GlObject fs = compile(gl, name, GL_FRAGMENT_SHADER, common, fragment);
  gl.AttachShader(program_.id(), vs.id());
  gl.AttachShader(program_.id(), fs.id());
  gl.LinkProgram(program_.id());
  GLint ok = 0;
  gl.GetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    gl.GetProgramiv(program_.id(), GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(size_t(std::max(n, 1)));
    gl.GetProgramInfoLog(program_.id(), GLsizei(log.size()), nullptr, log.data());
    throw RenderError(std::string("program ") + name + " does not link: " + log.data());
  }
}

GLint Program::require_uniform(const char* name) const {
  const GLint loc = gl_->GetUniformLocation(program_.id(), name);
  if (loc < 0) throw RenderError("program " + name_ + " has no uniform " + name + " (a typo, or unused and removed)");
  return loc;
}

}  // namespace geofig::render
