// SPDX-License-Identifier: MIT
// mesh_graph: the graph's Target::Field shader run through the current GL context, one slice of
// grid points per draw (mode 0), then the normals and albedos of the vertices (mode 1).
#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "fx/gl_context.h"
#include "fx/mesh.h"
#include "fx/renderer.h"
#include "gl/gl_program.h"

namespace fx {
namespace {

// Points per mode-1 draw: a 1024 x 128 texture.
constexpr int kPointsWidth = 1024;
constexpr int kPointsRows = 128;
// The coarse pass of automatic bounds.
constexpr int kCoarseResolution = 48;

void check_gl(const char* during) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw GlError("OpenGL error 0x" + std::to_string(e) + " during " + during);
}

// The GL objects of one meshing run, freed on every exit path.
class FieldSampler {
 public:
  explicit FieldSampler(const GeneratedShader& shader) {
    if (epoxy_gl_version() < 45) throw GlError("meshing needs OpenGL 4.5 core; the current context is older");
    program_ = gl::link_full_screen_program(shader);
    glCreateVertexArrays(1, &vertex_array_);
    GLint max_texture = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
    max_texture_ = max_texture;
  }
  ~FieldSampler() {
    // Unbind before deleting: a deleted program that stays current lives on until it is
    // unbound, and whoever restores "the program that was current" afterwards (the renderer
    // does) would then name a program that no longer exists (GL_INVALID_VALUE).
    glUseProgram(0);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    release_targets();
    if (points_texture_) glDeleteTextures(1, &points_texture_);
    if (vertex_array_) glDeleteVertexArrays(1, &vertex_array_);
    if (program_) glDeleteProgram(program_);
  }
  FieldSampler(const FieldSampler&) = delete;
  FieldSampler& operator=(const FieldSampler&) = delete;

  int max_texture() const { return max_texture_; }

  void set_common(double time) {
    glProgramUniform1f(program_, location("fx_time"), static_cast<float>(time));
    glProgramUniform1i(program_, location("fx_frame"), 0);
  }

  // Grid slices of `grid` (mode 0).
  void begin_grid(const MeshGrid& grid) {
    grid_ = grid;
    ensure_targets(grid.points(0), grid.points(1), 1);
    glProgramUniform1i(program_, location("fx_field_mode"), 0);
    glProgramUniform3f(program_, location("fx_field_origin"), static_cast<float>(grid.origin[0]),
                       static_cast<float>(grid.origin[1]), static_cast<float>(grid.origin[2]));
    const auto step = static_cast<float>(grid.step);
    glProgramUniform3f(program_, location("fx_field_step"), step, step, step);
  }

  void slice(int k, std::vector<float>& values) {
    const int w = grid_.points(0), h = grid_.points(1);
    glProgramUniform1f(program_, location("fx_field_z"), static_cast<float>(k));
    draw(w, h);
    values.resize(static_cast<size_t>(w) * static_cast<size_t>(h));
    glNamedFramebufferReadBuffer(framebuffer_, GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, values.data());
    check_gl("sampling the field");
  }

  // Normals (and albedos) at the mesh's vertices (mode 1), in batches.
  void shade_vertices(Mesh& mesh, double h, bool colors) {
    const size_t n = mesh.vertex_count();
    mesh.normals.assign(3 * n, 0.0f);
    if (colors) mesh.colors.assign(3 * n, 0.0f);
    glProgramUniform1i(program_, location("fx_field_mode"), 1);
    glProgramUniform1f(program_, location("fx_field_h"), static_cast<float>(h));
    glProgramUniform1i(program_, location("fx_field_colors"), colors ? 1 : 0);
    glProgramUniform1i(program_, location("fx_field_points"), 0);
    const int width = std::min(kPointsWidth, max_texture_);
    if (points_texture_ == 0) {
      glCreateTextures(GL_TEXTURE_2D, 1, &points_texture_);
      glTextureStorage2D(points_texture_, 1, GL_RGBA32F, width, kPointsRows);
      glTextureParameteri(points_texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTextureParameteri(points_texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    ensure_targets(width, kPointsRows, 2);
    const size_t batch = static_cast<size_t>(width) * kPointsRows;
    std::vector<float> in(4 * batch), normal(4 * batch), albedo(colors ? 4 * batch : 0);
    for (size_t first = 0; first < n; first += batch) {
      const size_t count = std::min(batch, n - first);
      const int rows = static_cast<int>((count + static_cast<size_t>(width) - 1) / static_cast<size_t>(width));
      std::fill(in.begin(), in.end(), 0.0f);
      for (size_t v = 0; v < count; ++v)
        for (size_t c = 0; c < 3; ++c) in[4 * v + c] = mesh.positions[3 * (first + v) + c];
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
      glTextureSubImage2D(points_texture_, 0, 0, 0, width, rows, GL_RGBA, GL_FLOAT, in.data());
      glBindTextureUnit(0, points_texture_);
      draw(width, rows);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
      glPixelStorei(GL_PACK_ALIGNMENT, 4);
      glNamedFramebufferReadBuffer(framebuffer_, GL_COLOR_ATTACHMENT0);
      glReadPixels(0, 0, width, rows, GL_RGBA, GL_FLOAT, normal.data());
      if (colors) {
        glNamedFramebufferReadBuffer(framebuffer_, GL_COLOR_ATTACHMENT1);
        glReadPixels(0, 0, width, rows, GL_RGBA, GL_FLOAT, albedo.data());
      }
      check_gl("shading the mesh's vertices");
      for (size_t v = 0; v < count; ++v) {
        float* out = &mesh.normals[3 * (first + v)];
        const float x = normal[4 * v], y = normal[4 * v + 1], z = normal[4 * v + 2];
        const float len = std::sqrt(x * x + y * y + z * z);
        if (std::isfinite(len) && len > 1e-12f) {
          out[0] = x / len, out[1] = y / len, out[2] = z / len;
        } else {
          out[0] = 0.0f, out[1] = 1.0f, out[2] = 0.0f;  // a flat spot of the field: any unit vector
        }
        if (colors) {
          for (size_t c = 0; c < 3; ++c) {
            const float a = albedo[4 * v + c];
            mesh.colors[3 * (first + v) + c] = std::isfinite(a) ? std::clamp(a, 0.0f, 1.0f) : 0.0f;
          }
        }
      }
    }
    glBindTextureUnit(0, 0);
  }

  // The scene's bounding sphere (mode 2: centre xyz, radius w, negative when unbounded): the
  // sphere the renderer's march clips to (nodes/output/render.glsl, fx_scene_bound).
  std::array<float, 4> scene_bound() {
    ensure_targets(1, 1, 2);
    glProgramUniform1i(program_, location("fx_field_mode"), 2);
    draw(1, 1);
    std::array<float, 4> bound{};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glNamedFramebufferReadBuffer(framebuffer_, GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, bound.data());
    check_gl("reading the scene's bound");
    return bound;
  }

 private:
  GLint location(const char* name) const { return glGetUniformLocation(program_, name); }

  void draw(int w, int h) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, w, h);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program_);
    glBindVertexArray(vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }

  void ensure_targets(int w, int h, int attachments) {
    if (framebuffer_ && w == target_w_ && h == target_h_ && attachments == attachments_) return;
    release_targets();
    if (w > max_texture_ || h > max_texture_) {
      throw GlError("the grid needs a " + std::to_string(w) + "x" + std::to_string(h) +
                    " target; this GL allows at most " + std::to_string(max_texture_));
    }
    glCreateFramebuffers(1, &framebuffer_);
    GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    for (int a = 0; a < attachments; ++a) {
      glCreateTextures(GL_TEXTURE_2D, 1, &targets_[a]);
      glTextureStorage2D(targets_[a], 1, attachments == 1 ? GL_R32F : GL_RGBA32F, w, h);
      glNamedFramebufferTexture(framebuffer_, buffers[a], targets_[a], 0);
    }
    glNamedFramebufferDrawBuffers(framebuffer_, attachments, buffers);
    if (glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      release_targets();
      throw GlError("cannot make a " + std::to_string(w) + "x" + std::to_string(h) + " float target for meshing");
    }
    target_w_ = w, target_h_ = h, attachments_ = attachments;
  }

  void release_targets() {
    if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
    for (GLuint& t : targets_)
      if (t) glDeleteTextures(1, &t), t = 0;
    framebuffer_ = 0;
    target_w_ = target_h_ = attachments_ = 0;
  }

  GLuint program_ = 0, vertex_array_ = 0, framebuffer_ = 0, targets_[2] = {0, 0}, points_texture_ = 0;
  int target_w_ = 0, target_h_ = 0, attachments_ = 0, max_texture_ = 0;
  MeshGrid grid_;
};

[[noreturn]] void no_surface(const Box3& box) {
  Diagnostic d;
  char text[256];
  std::snprintf(text, sizeof text,
                "the field has no surface in the box [%g, %g, %g] - [%g, %g, %g] (it is positive everywhere "
                "sampled); nothing written. Try --bounds or a higher --resolution",
                box.min[0], box.min[1], box.min[2], box.max[0], box.max[1], box.max[2]);
  d.message = text;
  throw InputError({d});
}

// Shrinks `box` to where the field comes within a coarse voxel diagonal of the surface, plus a
// margin of one coarse voxel (kept inside `box`). Returns nullopt when nothing comes near.
std::optional<Box3> shrink_to_surface(FieldSampler& sampler, const Box3& box) {
  const MeshGrid grid = make_mesh_grid(box, kCoarseResolution);
  sampler.begin_grid(grid);
  const double near = grid.step * std::sqrt(3.0);
  int lo[3] = {1 << 30, 1 << 30, 1 << 30}, hi[3] = {-1, -1, -1};
  std::vector<float> values;
  for (int k = 0; k < grid.points(2); ++k) {
    sampler.slice(k, values);
    for (int j = 0; j < grid.points(1); ++j) {
      for (int i = 0; i < grid.points(0); ++i) {
        const float v = values[static_cast<size_t>(j) * static_cast<size_t>(grid.points(0)) + static_cast<size_t>(i)];
        if (!(v < near)) continue;
        const int g[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], g[a]), hi[a] = std::max(hi[a], g[a]);
      }
    }
  }
  if (hi[0] < 0) return std::nullopt;
  Box3 out;
  for (size_t a = 0; a < 3; ++a) {
    out.min[a] = std::max(box.min[a], grid.origin[a] + grid.step * (lo[a] - 1));
    out.max[a] = std::min(box.max[a], grid.origin[a] + grid.step * (hi[a] + 1));
    if (!(out.max[a] > out.min[a])) out.max[a] = out.min[a] + grid.step;
  }
  return out;
}

// Where the automatic mesh bounds look: the cube around the scene's bounding sphere, the same
// one the renderer marches in (automatic, or the render node's bound_radius), else kDefaultMeshBox.
Box3 search_box(FieldSampler& sampler) {
  const std::array<float, 4> b = sampler.scene_bound();
  if (!(b[3] > 0.0f) || !std::isfinite(b[3]) || !std::isfinite(b[0] + b[1] + b[2])) return kDefaultMeshBox;
  Box3 box;
  // A sphere that fits the surface exactly (a sphere node) would put the surface on the box's
  // faces, where marching cubes cannot close it: 10% more.
  const double r = 1.1 * b[3];
  for (size_t a = 0; a < 3; ++a) box.min[a] = b[a] - r, box.max[a] = b[a] + r;
  return box;
}

}  // namespace

Box3 graph_bounding_box(const Graph& graph, const NodeLibrary& library) {
  const Node* output = graph.find(graph.output);
  const NodeDef* def = output != nullptr ? library.find(output->type) : nullptr;
  if (def == nullptr || def->find_param("bound_radius") == nullptr || def->find_param("bound_center") == nullptr) {
    return kDefaultMeshBox;
  }
  auto param = [&](const char* name) {
    auto it = output->params.find(name);
    const ParamDef* p = def->find_param(name);
    return value_components(it == output->params.end() ? p->default_value : it->second, p->options);
  };
  const std::vector<double> radius = param("bound_radius"), centre = param("bound_center");
  if (radius.empty() || !(radius[0] > 0.0) || centre.size() != 3) return kDefaultMeshBox;
  Box3 box;
  for (size_t a = 0; a < 3; ++a) box.min[a] = centre[a] - radius[0], box.max[a] = centre[a] + radius[0];
  return box;
}

MeshResult mesh_graph(const Graph& graph, const NodeLibrary& library, const MeshSettings& settings) {
  if (settings.resolution < kMinMeshResolution || settings.resolution > kMaxMeshResolution) {
    throw std::invalid_argument("mesh resolution out of range");
  }
  const GeneratedShader shader = generate_shader(graph, library, {Target::Field, true});
  FieldSampler sampler(shader);
  sampler.set_common(settings.time);

  MeshResult result;
  if (settings.bounds) {
    result.bounds = *settings.bounds;
  } else {
    const Box3 search = search_box(sampler);
    const std::optional<Box3> shrunk = shrink_to_surface(sampler, search);
    if (!shrunk) no_surface(search);
    result.bounds = *shrunk;
  }
  result.grid = make_mesh_grid(result.bounds, settings.resolution);
  sampler.begin_grid(result.grid);
  result.mesh = extract_isosurface(
      result.grid, [&](int k, std::vector<float>& values) { sampler.slice(k, values); }, settings.progress);
  if (result.mesh.indices.empty()) no_surface(result.bounds);
  sampler.shade_vertices(result.mesh, 0.5 * result.grid.step, settings.colors);
  return result;
}

}  // namespace fx
