// Small GL helpers of the renderer: shader programs, static meshes (position + normal,
// indexed) and a per-frame batch of coloured triangles for the overlays. Each owns its GL names
// (gl::Name), so they are freed however the owner goes away.
#pragma once

#include <cstdint>
#include <vector>

#include "aif/render/math3d.hpp"
#include "render/gl.hpp"
#include "render/gl_name.hpp"

namespace aif::render::gl {

// Compiles and links; throws std::runtime_error with the driver's log on failure.
Program make_program(const char* vertex_source, const char* fragment_source);

struct Mesh {
  VertexArray vao;
  Buffer vbo, ebo;
  GLsizei count = 0;
  void draw() const;
};

// Interleaved x y z nx ny nz per vertex.
struct MeshData {
  std::vector<float> vertices;
  std::vector<uint32_t> indices;
  void add_vertex(Vec3f p, Vec3f n);
};
Mesh upload(const MeshData& data);

// Unit shapes, centred on the origin: a cube of edge 1; a cylinder of radius 1 and height 1
// along z; a sphere of radius 1; a disc of radius 1 in the z = 0 plane facing +z; an annulus
// from `inner` to 1 in the same plane.
MeshData cube_mesh();
MeshData cylinder_mesh(int segments);
MeshData sphere_mesh(int slices, int stacks);
MeshData disc_mesh(int segments);
MeshData ring_mesh(int segments, float inner);

// Coloured triangles rebuilt every frame (x y z r g b a per vertex, non-indexed).
class ColorBatch {
 public:
  void create();  // makes the GL names (in the current context)
  void clear() { data_.clear(); }
  bool empty() const { return data_.empty(); }
  void vertex(Vec3f p, Rgba c);
  void triangle(Vec3f a, Vec3f b, Vec3f c, Rgba color);
  // A flat band of `width` along the polyline segment a -> b, in the plane z = a.z.
  void segment(Vec3f a, Vec3f b, float width, Rgba color);
  // A flat disc of `radius` at p (z = p.z), `segments` triangles.
  void disc(Vec3f p, float radius, Rgba color, int segments = 12);
  // Vertices so far (to draw the batch in parts after one upload).
  GLint size() const { return static_cast<GLint>(data_.size() / 7); }
  // Uploads everything added since clear(); once per frame (a software rasteriser would wait
  // for the draws that use the old contents before overwriting them).
  void upload();
  // Draws vertices [first, end) of the uploaded batch as triangles (the caller binds the
  // program).
  void draw(GLint first, GLint end);

 private:
  VertexArray vao_;
  Buffer vbo_;
  size_t capacity_ = 0;
  std::vector<float> data_;
};

}  // namespace aif::render::gl
