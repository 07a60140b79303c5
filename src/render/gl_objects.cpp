#include "render/gl_objects.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aif::render::gl {

namespace {

constexpr float kTau = 6.28318530717958647692f;

Shader compile(GLenum type, const char* source) {
  Shader s(glCreateShader(type));
  glShaderSource(s.get(), 1, &source, nullptr);
  glCompileShader(s.get());
  GLint ok = 0;
  glGetShaderiv(s.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s.get(), sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader compile: ") + log);
  }
  return s;
}

}  // namespace

Program make_program(const char* vertex_source, const char* fragment_source) {
  const Shader vs = compile(GL_VERTEX_SHADER, vertex_source);
  const Shader fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  Program p(glCreateProgram());
  glAttachShader(p.get(), vs.get());
  glAttachShader(p.get(), fs.get());
  glLinkProgram(p.get());
  GLint ok = 0;
  glGetProgramiv(p.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(p.get(), sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader link: ") + log);
  }
  return p;  // the shaders go with vs and fs: a linked program keeps what it needs
}

void Mesh::draw() const {
  glBindVertexArray(vao.get());
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
}

void MeshData::add_vertex(Vec3f p, Vec3f n) {
  vertices.insert(vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
}

Mesh upload(const MeshData& d) {
  Mesh m;
  m.vao = VertexArray::generate();
  m.vbo = Buffer::generate();
  m.ebo = Buffer::generate();
  glBindVertexArray(m.vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(d.vertices.size() * sizeof(float)),
               d.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(d.indices.size() * sizeof(uint32_t)),
               d.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  m.count = static_cast<GLsizei>(d.indices.size());
  return m;
}

MeshData cube_mesh() {
  MeshData d;
  const Vec3f normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3f n : normals) {
    // Two axes spanning the face, oriented so (u x v) = n.
    Vec3f u = std::fabs(n.z) > 0.5f ? Vec3f{1, 0, 0} : Vec3f{0, 0, 1};
    Vec3f v = cross(n, u);
    u = cross(v, n);
    const auto base = static_cast<uint32_t>(d.vertices.size() / 6);
    for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
      d.add_vertex(n * 0.5f + u * (0.5f * a) + v * (0.5f * b), n);
    d.indices.insert(d.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return d;
}

MeshData cylinder_mesh(int segments) {
  MeshData d;
  const int n = segments;
  for (int i = 0; i <= n; ++i) {  // side
    const float a = kTau * i / n;
    const Vec3f r{std::cos(a), std::sin(a), 0.0f};
    d.add_vertex({r.x, r.y, -0.5f}, r);
    d.add_vertex({r.x, r.y, 0.5f}, r);
  }
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<uint32_t>(2 * i);
    d.indices.insert(d.indices.end(), {k, k + 2, k + 3, k, k + 3, k + 1});
  }
  for (const float z : {-0.5f, 0.5f}) {  // caps
    const Vec3f nz{0, 0, z > 0 ? 1.0f : -1.0f};
    const auto c = static_cast<uint32_t>(d.vertices.size() / 6);
    d.add_vertex({0, 0, z}, nz);
    for (int i = 0; i <= n; ++i) {
      const float a = kTau * i / n;
      d.add_vertex({std::cos(a), std::sin(a), z}, nz);
    }
    for (int i = 0; i < n; ++i) {
      const auto k = c + 1 + static_cast<uint32_t>(i);
      if (z > 0)
        d.indices.insert(d.indices.end(), {c, k, k + 1});
      else
        d.indices.insert(d.indices.end(), {c, k + 1, k});
    }
  }
  return d;
}

MeshData sphere_mesh(int slices, int stacks) {
  MeshData d;
  for (int j = 0; j <= stacks; ++j) {
    const float phi = 0.5f * kTau * j / stacks;  // 0 at the north pole
    for (int i = 0; i <= slices; ++i) {
      const float th = kTau * i / slices;
      const Vec3f p{std::sin(phi) * std::cos(th), std::sin(phi) * std::sin(th), std::cos(phi)};
      d.add_vertex(p, p);
    }
  }
  const auto row = static_cast<uint32_t>(slices + 1);
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const auto k = static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i);
      d.indices.insert(d.indices.end(), {k, k + row, k + row + 1, k, k + row + 1, k + 1});
    }
  return d;
}

MeshData disc_mesh(int segments) {
  MeshData d;
  const Vec3f up{0, 0, 1};
  d.add_vertex({0, 0, 0}, up);
  for (int i = 0; i <= segments; ++i) {
    const float a = kTau * i / segments;
    d.add_vertex({std::cos(a), std::sin(a), 0}, up);
  }
  for (int i = 0; i < segments; ++i) {
    const auto k = static_cast<uint32_t>(i + 1);
    d.indices.insert(d.indices.end(), {0u, k, k + 1});
  }
  return d;
}

MeshData ring_mesh(int segments, float inner) {
  MeshData d;
  const Vec3f up{0, 0, 1};
  for (int i = 0; i <= segments; ++i) {
    const float a = kTau * i / segments;
    d.add_vertex({inner * std::cos(a), inner * std::sin(a), 0}, up);
    d.add_vertex({std::cos(a), std::sin(a), 0}, up);
  }
  for (int i = 0; i < segments; ++i) {
    const auto k = static_cast<uint32_t>(2 * i);
    d.indices.insert(d.indices.end(), {k, k + 1, k + 3, k, k + 3, k + 2});
  }
  return d;
}

void ColorBatch::create() {
  vao_ = VertexArray::generate();
  vbo_ = Buffer::generate();
  glBindVertexArray(vao_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

void ColorBatch::vertex(Vec3f p, Rgba c) {
  data_.insert(data_.end(), {p.x, p.y, p.z, c.r, c.g, c.b, c.a});
}

void ColorBatch::triangle(Vec3f a, Vec3f b, Vec3f c, Rgba color) {
  vertex(a, color);
  vertex(b, color);
  vertex(c, color);
}

void ColorBatch::segment(Vec3f a, Vec3f b, float width, Rgba color) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len < 1e-6f) return;
  const Vec3f side{-dy / len * 0.5f * width, dx / len * 0.5f * width, 0.0f};
  const Vec3f bb{b.x, b.y, a.z};
  triangle(a - side, bb - side, bb + side, color);
  triangle(a - side, bb + side, a + side, color);
}

void ColorBatch::disc(Vec3f p, float radius, Rgba color, int segments) {
  for (int i = 0; i < segments; ++i) {
    const float a0 = kTau * i / segments, a1 = kTau * (i + 1) / segments;
    triangle(p, p + Vec3f{radius * std::cos(a0), radius * std::sin(a0), 0},
             p + Vec3f{radius * std::cos(a1), radius * std::sin(a1), 0}, color);
  }
}

void ColorBatch::upload() {
  if (data_.empty()) return;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
  const size_t bytes = data_.size() * sizeof(float);
  if (bytes > capacity_) capacity_ = bytes * 2;
  // Orphan the old storage: no wait for last frame's draws.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_STREAM_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data_.data());
}

void ColorBatch::draw(GLint first, GLint end) {
  if (end <= first) return;
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, first, end - first);
  glBindVertexArray(0);
}

}  // namespace aif::render::gl
