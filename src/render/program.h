// A linked GLSL program, and its uniforms as typed handles resolved once at
// link time (render/program_uniforms.h): a uniform name the program does not
// have is an error when the renderer starts, in every build, never GL's
// silent location -1 or a look-up by string on every draw.
#pragma once

#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "render/gl_object.h"

namespace geofig::render {

class Program {
 public:
  Program() = default;
  // Compiles "#version 450 core" + common + each stage's source; throws
  // RenderError with the driver's log when a stage fails to compile or link.
  Program(const GlApi& gl, const char* name, const char* vertex, const char* fragment, const char* common = "");

  void use() const { gl_->UseProgram(program_.id()); }
  const GlApi& gl() const { return *gl_; }
  // The location of a uniform the program must have; throws RenderError
  // naming the program and the uniform when it has none (a typo, or a
  // uniform the compiler removed as unused).
  GLint require_uniform(const char* name) const;

 private:
  const GlApi* gl_ = nullptr;
  GlObject program_;
  std::string name_;
};

// A uniform of type T (int, float, a code of the shader contract, Eigen's
// Vector2f..4f, Matrix4f; a sampler is the int of its texture unit), its
// location found once. Set it while its program is in use.
template <class T>
class Uniform {
 public:
  Uniform() = default;
  Uniform(const Program& p, const char* name) : gl_(&p.gl()), location_(p.require_uniform(name)) {}

  void set(const T& v) const {
    if constexpr (std::is_enum_v<T>) {
      gl_->Uniform1i(location_, static_cast<int>(v));  // the int the shader compares
    } else if constexpr (std::is_same_v<T, int>) {
      gl_->Uniform1i(location_, v);
    } else if constexpr (std::is_same_v<T, float>) {
      gl_->Uniform1f(location_, v);
    } else if constexpr (std::is_same_v<T, Eigen::Vector2f>) {
      gl_->Uniform2f(location_, v.x(), v.y());
    } else if constexpr (std::is_same_v<T, Eigen::Vector3f>) {
      gl_->Uniform3f(location_, v.x(), v.y(), v.z());
    } else if constexpr (std::is_same_v<T, Eigen::Vector4f>) {
      gl_->Uniform4f(location_, v.x(), v.y(), v.z(), v.w());
    } else {
      static_assert(std::is_same_v<T, Eigen::Matrix4f>, "a uniform type the shaders use");
      gl_->UniformMatrix4fv(location_, 1, GL_FALSE, v.data());
    }
  }

 private:
  const GlApi* gl_ = nullptr;
  GLint location_ = -1;
};

}  // namespace geofig::render
