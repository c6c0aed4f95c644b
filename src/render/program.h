// A linked GLSL program with cached uniform locations.
#pragma once

#include <string>
#include <type_traits>
#include <unordered_map>

#include "render/gl_object.h"

namespace geofig::render {

class Program {
 public:
  Program() = default;
  // Compiles "#version 450 core" + common + each stage's source; throws
  // RenderError with the driver's log when a stage fails to compile or link.
  Program(const GlApi& gl, const char* name, const char* vertex, const char* fragment, const char* common = "");

  void use() const { gl_->UseProgram(program_.id()); }
  // The uniform's location. In a debug build a name the linked program does
  // not have throws RenderError (a typo, or a uniform the compiler removed as
  // unused), instead of GL silently ignoring location -1.
  GLint uniform(const char* name);

  void set(const char* name, int v) { gl_->Uniform1i(uniform(name), v); }
  // A code of the shader contract (shader_contract.h), as the int the shader compares.
  template <class Code>
    requires std::is_enum_v<Code>
  void set(const char* name, Code v) {
    set(name, static_cast<int>(v));
  }
  void set(const char* name, float v) { gl_->Uniform1f(uniform(name), v); }
  void set(const char* name, float x, float y) { gl_->Uniform2f(uniform(name), x, y); }
  void set(const char* name, float x, float y, float z) { gl_->Uniform3f(uniform(name), x, y, z); }
  void set(const char* name, float x, float y, float z, float w) { gl_->Uniform4f(uniform(name), x, y, z, w); }
  void set_matrix(const char* name, const float* column_major) { gl_->UniformMatrix4fv(uniform(name), 1, GL_FALSE, column_major); }

 private:
  const GlApi* gl_ = nullptr;
  GlObject program_;
  std::string name_;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace geofig::render
