// One OpenGL object name that deletes itself, so a constructor that throws half way (a shader
// that does not link, an incomplete framebuffer) leaks none of the names it had made: the
// members built so far are destroyed as usual. Move-only; needs the context that made it to be
// current when it is destroyed, like every GL call.
#pragma once

#include <utility>

#include "render/gl.hpp"

namespace aif::render::gl {

enum class NameKind { kShader, kProgram, kBuffer, kVertexArray, kTexture, kFramebuffer, kRenderbuffer };

template <NameKind Kind>
class Name {
 public:
  Name() = default;
  explicit Name(GLuint id) : id_(id) {}
  ~Name() { reset(); }
  Name(Name&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Name& operator=(Name&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Name(const Name&) = delete;
  Name& operator=(const Name&) = delete;

  // A new name of this kind (shaders and programs are created by glCreate* and adopted).
  static Name generate() {
    GLuint id = 0;
    if constexpr (Kind == NameKind::kBuffer) glGenBuffers(1, &id);
    if constexpr (Kind == NameKind::kVertexArray) glGenVertexArrays(1, &id);
    if constexpr (Kind == NameKind::kTexture) glGenTextures(1, &id);
    if constexpr (Kind == NameKind::kFramebuffer) glGenFramebuffers(1, &id);
    if constexpr (Kind == NameKind::kRenderbuffer) glGenRenderbuffers(1, &id);
    return Name(id);
  }

  GLuint get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

  void reset() {
    if (id_ == 0) return;
    if constexpr (Kind == NameKind::kShader) glDeleteShader(id_);
    if constexpr (Kind == NameKind::kProgram) glDeleteProgram(id_);
    if constexpr (Kind == NameKind::kBuffer) glDeleteBuffers(1, &id_);
    if constexpr (Kind == NameKind::kVertexArray) glDeleteVertexArrays(1, &id_);
    if constexpr (Kind == NameKind::kTexture) glDeleteTextures(1, &id_);
    if constexpr (Kind == NameKind::kFramebuffer) glDeleteFramebuffers(1, &id_);
    if constexpr (Kind == NameKind::kRenderbuffer) glDeleteRenderbuffers(1, &id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

using Shader = Name<NameKind::kShader>;
using Program = Name<NameKind::kProgram>;
using Buffer = Name<NameKind::kBuffer>;
using VertexArray = Name<NameKind::kVertexArray>;
using Texture = Name<NameKind::kTexture>;
using FramebufferName = Name<NameKind::kFramebuffer>;
using Renderbuffer = Name<NameKind::kRenderbuffer>;

}  // namespace aif::render::gl
