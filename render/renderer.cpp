#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "render/gl_api.h"
#include "render/overlay.h"
#include "render/sphere_cull.h"

namespace qs::render {

namespace {

const char* kSphereVertex = R"(#version 330 core
layout(location = 0) in vec4 a_sphere;  // centre xyz (m), radius (m)
layout(location = 1) in vec4 a_color;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec3 v_pos;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_color;
void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  vec3 c = (u_view * vec4(a_sphere.xyz, 1.0)).xyz;
  float r = a_sphere.w;
  float d2 = dot(c, c);
  v_centre = c;
  v_radius = r;
  v_color = a_color.rgb;
  v_pos = c;
  if (d2 <= r * r * 1.0001 || r <= 0.0) {  // eye inside the sphere: drop it
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  // A quad facing the eye through the centre, half-size = the silhouette cone's radius there.
  float d = sqrt(d2);
  vec3 w = c / d;
  vec3 a = abs(w.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(a, w));
  vec3 v = cross(w, u);
  float s = r * d / sqrt(d2 - r * r);
  vec3 p = c + (corner.x * u + corner.y * v) * s;
  v_pos = p;
  gl_Position = u_proj * vec4(p, 1.0);
}
)";

const char* kSphereFragment = R"(#version 330 core
in vec3 v_pos;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_color;
uniform mat4 u_proj;
uniform float u_ambient;
out vec4 o_color;
void main() {
  vec3 dir = normalize(v_pos);               // eye ray (the eye is the origin of view space)
  float b = dot(dir, v_centre);
  vec3 q = v_centre - b * dir;               // centre's offset from the ray
  float h = v_radius * v_radius - dot(q, q);
  if (h < 0.0) discard;
  vec3 hit = (b - sqrt(h)) * dir;
  vec3 n = (hit - v_centre) / v_radius;
  float lambert = max(dot(n, -dir), 0.0);    // headlight
  o_color = vec4(v_color * (u_ambient + (1.0 - u_ambient) * lambert), 1.0);
  vec4 clip = u_proj * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
}
)";

// Point sprites: one vertex per sphere, centred on the exact screen footprint of the sphere
// (the tangent directions at theta +- asin(r / d) from the centre's direction theta, per axis), sized to hold it; the fragment rebuilds
// its eye ray from gl_FragCoord. Only for spheres whose footprint lies inside the view and
// within the largest point size (sphere_cull.h sorts them); the rest go through the quads.
const char* kPointVertex = R"(#version 330 core
layout(location = 0) in vec4 a_sphere;
layout(location = 1) in vec4 a_color;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec2 u_viewport;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_color;
// tan(theta -+ alpha) with tan(theta) = x / z, tan(alpha) = r / sqrt(d^2 - r^2), d^2 = x^2 + z^2,
// without trigonometric functions (slow in llvmpipe's shaders).
vec2 extent(float x, float z, float r, float scale) {
  float w = sqrt(max(x * x + z * z - r * r, 1e-30));
  return scale * vec2((x * w - r * z) / (z * w + x * r), (x * w + r * z) / (z * w - x * r));
}
void main() {
  vec3 c = (u_view * vec4(a_sphere.xyz, 1.0)).xyz;
  float r = a_sphere.w;
  v_centre = c;
  v_radius = r;
  v_color = a_color.rgb;
  vec2 ex = extent(c.x, -c.z, r, u_proj[0][0]);
  vec2 ey = extent(c.y, -c.z, r, u_proj[1][1]);
  vec2 size = 0.5 * vec2(ex.y - ex.x, ey.y - ey.x) * u_viewport;
  gl_PointSize = max(size.x, size.y) + 2.0;
  gl_Position = vec4(0.5 * (ex.x + ex.y), 0.5 * (ey.x + ey.y), 0.0, 1.0);
}
)";

const char* kPointFragment = R"(#version 330 core
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_color;
uniform mat4 u_proj;
uniform vec2 u_viewport;
uniform float u_ambient;
out vec4 o_color;
void main() {
  vec2 ndc = gl_FragCoord.xy / u_viewport * 2.0 - 1.0;
  vec3 dir = normalize(vec3(ndc.x / u_proj[0][0], ndc.y / u_proj[1][1], -1.0));
  float b = dot(dir, v_centre);
  vec3 q = v_centre - b * dir;
  float h = v_radius * v_radius - dot(q, q);
  if (h < 0.0) discard;
  vec3 hit = (b - sqrt(h)) * dir;
  vec3 n = (hit - v_centre) / v_radius;
  float lambert = max(dot(n, -dir), 0.0);
  o_color = vec4(v_color * (u_ambient + (1.0 - u_ambient) * lambert), 1.0);
  vec4 clip = u_proj * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
}
)";

const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_color;
uniform mat4 u_mvp;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_mvp * vec4(a_pos, 1.0);
}
)";

const char* kFlatFragment = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
)";

constexpr float kAmbient = 0.25f;  // share of a sphere's colour at its silhouette

struct SphereInstance {
  float x, y, z, r;
  std::uint8_t c[4];
};

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

FlatVertex flat(const Eigen::Vector3f& p, const Color& c) {
  return {p.x(), p.y(), p.z(), toByte(c.r), toByte(c.g), toByte(c.b), toByte(c.a)};
}

// Grows a box by a point.
void grow(Eigen::Vector3f& lo, Eigen::Vector3f& hi, const Eigen::Vector3f& p, float r = 0.0f) {
  lo = lo.cwiseMin(p - Eigen::Vector3f::Constant(r));
  hi = hi.cwiseMax(p + Eigen::Vector3f::Constant(r));
}

Color cellColor(const CellGrid& g, std::size_t index, float alpha) {
  Color c = index < g.value.size() ? mapValue(g.scale, g.value[index]) : Color{0.5f, 0.5f, 0.5f};
  c.a = alpha;
  return c;
}

// The two in-plane axes of a face normal to `axis`.
void otherAxes(int axis, int& a, int& b) {
  a = (axis + 1) % 3;
  b = (axis + 2) % 3;
}

void pushQuad(std::vector<FlatVertex>& out, const Eigen::Vector3f* p, const Color& c) {
  out.insert(out.end(), {flat(p[0], c), flat(p[1], c), flat(p[2], c), flat(p[0], c),
                         flat(p[2], c), flat(p[3], c)});
}

}  // namespace

struct Renderer::Impl {
  GlContext& context;
  GlApi gl;
  GLuint sphere_program = 0, point_program = 0, flat_program = 0;
  GLint sphere_view = -1, sphere_proj = -1, sphere_ambient = -1, flat_mvp = -1;
  GLint point_view = -1, point_proj = -1, point_ambient = -1, point_viewport = -1;
  GLuint sphere_vao = 0, sphere_vbo = 0, point_vao = 0, flat_vao = 0, flat_vbo = 0;
  float max_line_width = 1.0f;
  float max_point_size = 1.0f;
  int width = 0, height = 0;

  bool cull = true;               // occlusion culling of spheres (sphere_cull.h)
  std::size_t last_drawn = 0;     // spheres sent to GL in the last frame

  // Per-frame scratch (kept to avoid reallocating).
  std::vector<SphereInstance> instances;
  std::vector<std::uint32_t> visible, as_quads;
  std::vector<float> cull_tiles;
  std::vector<FlatVertex> lines, translucent, overlay;
  struct Piece {
    float depth;
    std::size_t first;  // first vertex in `pieces_src`
    std::size_t count;
  };
  std::vector<FlatVertex> pieces_src;
  std::vector<Piece> pieces;

  explicit Impl(GlContext& c) : context(c) {
    std::string missing;
    if (!loadGlApi(context, gl, &missing)) {
      throw std::runtime_error("renderer: the GL context lacks " + missing);
    }
    sphere_program = link(kSphereVertex, kSphereFragment, "sphere");
    flat_program = link(kFlatVertex, kFlatFragment, "flat");
    point_program = link(kPointVertex, kPointFragment, "point sphere");
    point_view = gl.GetUniformLocation(point_program, "u_view");
    point_proj = gl.GetUniformLocation(point_program, "u_proj");
    point_ambient = gl.GetUniformLocation(point_program, "u_ambient");
    point_viewport = gl.GetUniformLocation(point_program, "u_viewport");
    sphere_view = gl.GetUniformLocation(sphere_program, "u_view");
    sphere_proj = gl.GetUniformLocation(sphere_program, "u_proj");
    sphere_ambient = gl.GetUniformLocation(sphere_program, "u_ambient");
    flat_mvp = gl.GetUniformLocation(flat_program, "u_mvp");

    gl.GenVertexArrays(1, &sphere_vao);
    gl.GenBuffers(1, &sphere_vbo);
    gl.BindVertexArray(sphere_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance), nullptr);
    gl.VertexAttribDivisor(0, 1);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(SphereInstance),
                           reinterpret_cast<void*>(offsetof(SphereInstance, c)));
    gl.VertexAttribDivisor(1, 1);

    gl.GenVertexArrays(1, &point_vao);
    gl.BindVertexArray(point_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(SphereInstance),
                           reinterpret_cast<void*>(offsetof(SphereInstance, c)));

    gl.GenVertexArrays(1, &flat_vao);
    gl.GenBuffers(1, &flat_vbo);
    gl.BindVertexArray(flat_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, flat_vbo);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(FlatVertex), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(FlatVertex),
                           reinterpret_cast<void*>(offsetof(FlatVertex, r)));
    gl.BindVertexArray(0);

    GLfloat range[2] = {1.0f, 1.0f};
    gl.GetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
    max_line_width = range[1];
    GLfloat points[2] = {1.0f, 1.0f};
    gl.GetFloatv(GL_POINT_SIZE_RANGE, points);
    max_point_size = points[1];
    while (gl.GetError() != GL_NO_ERROR) {
    }
  }

  ~Impl() {
    gl.DeleteBuffers(1, &sphere_vbo);
    gl.DeleteBuffers(1, &flat_vbo);
    gl.DeleteVertexArrays(1, &sphere_vao);
    gl.DeleteVertexArrays(1, &point_vao);
    gl.DeleteProgram(point_program);
    gl.DeleteVertexArrays(1, &flat_vao);
    gl.DeleteProgram(sphere_program);
    gl.DeleteProgram(flat_program);
  }

  GLuint compile(GLenum kind, const char* source, const char* name) {
    const GLuint s = gl.CreateShader(kind);
    gl.ShaderSource(s, 1, &source, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("renderer: shader ") + name + ": " + log);
    }
    return s;
  }

  GLuint link(const char* vs, const char* fs, const char* name) {
    const GLuint v = compile(GL_VERTEX_SHADER, vs, name);
    const GLuint f = compile(GL_FRAGMENT_SHADER, fs, name);
    const GLuint p = gl.CreateProgram();
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("renderer: program ") + name + ": " + log);
    }
    return p;
  }

  void drawFlat(const std::vector<FlatVertex>& v, GLenum mode, const Eigen::Matrix4f& mvp) {
    if (v.empty()) return;
    gl.UseProgram(flat_program);
    gl.UniformMatrix4fv(flat_mvp, 1, GL_FALSE, mvp.data());
    gl.BindVertexArray(flat_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, flat_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(FlatVertex)),
                  v.data(), GL_STREAM_DRAW);
    gl.DrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  }

  void drawSpheres(const SphereSet& s, const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj,
                   float near) {
    const std::size_t total = s.size();
    if (total == 0) return;
    classifySpheres(s, view, proj(1, 1), proj(1, 1) / proj(0, 0), width, height, near, cull,
                    max_point_size, visible, as_quads, cull_tiles);
    const std::size_t n_points = visible.size();
    visible.insert(visible.end(), as_quads.begin(), as_quads.end());
    const std::size_t n = visible.size();
    last_drawn = n;
    if (n == 0) return;
    instances.resize(n);
    const std::uint8_t sr = toByte(s.single.r), sg = toByte(s.single.g), sb = toByte(s.single.b);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = visible[k];
      SphereInstance& q = instances[k];
      q.x = s.centre[i].x();
      q.y = s.centre[i].y();
      q.z = s.centre[i].z();
      q.r = i < s.radius.size() ? s.radius[i] : 0.0f;
      Color c;
      if (s.mode == ColorMode::kScalar && i < s.scalar.size()) {
        c = mapValue(s.scale, s.scalar[i]);
      } else if (s.mode == ColorMode::kRgb && i < s.rgb.size()) {
        c = s.rgb[i];
      } else {
        q.c[0] = sr, q.c[1] = sg, q.c[2] = sb, q.c[3] = 255;
        continue;
      }
      q.c[0] = toByte(c.r), q.c[1] = toByte(c.g), q.c[2] = toByte(c.b), q.c[3] = 255;
    }
    gl.BindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(n * sizeof(SphereInstance)),
                  instances.data(), GL_STREAM_DRAW);
    if (n_points > 0) {
      gl.UseProgram(point_program);
      gl.UniformMatrix4fv(point_view, 1, GL_FALSE, view.data());
      gl.UniformMatrix4fv(point_proj, 1, GL_FALSE, proj.data());
      gl.Uniform1f(point_ambient, kAmbient);
      gl.Uniform2f(point_viewport, static_cast<float>(width), static_cast<float>(height));
      gl.Enable(GL_PROGRAM_POINT_SIZE);
      gl.BindVertexArray(point_vao);
      gl.DrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n_points));
      gl.Disable(GL_PROGRAM_POINT_SIZE);
    }
    if (n > n_points) {
      // No base instance in GL 3.3: point the instanced attributes at the quads' part.
      gl.UseProgram(sphere_program);
      gl.UniformMatrix4fv(sphere_view, 1, GL_FALSE, view.data());
      gl.UniformMatrix4fv(sphere_proj, 1, GL_FALSE, proj.data());
      gl.Uniform1f(sphere_ambient, kAmbient);
      gl.BindVertexArray(sphere_vao);
      const std::size_t base = n_points * sizeof(SphereInstance);
      gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance),
                             reinterpret_cast<void*>(base));
      gl.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(SphereInstance),
                             reinterpret_cast<void*>(base + offsetof(SphereInstance, c)));
      gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(n - n_points));
    }
  }

  // Translucent pieces (one per cell box / quad), kept with a depth for back-to-front order.
  void beginPiece() { pieces.push_back({0.0f, pieces_src.size(), 0}); }
  void endPiece(const Eigen::Vector3f& centre, const Eigen::Vector3f& eye) {
    Piece& p = pieces.back();
    p.count = pieces_src.size() - p.first;
    p.depth = (centre - eye).squaredNorm();
  }

  void cellGeometry(const CellGrid& g, const Eigen::Vector3f& eye) {
    const Eigen::Vector3i n = g.n;
    if (n.minCoeff() <= 0) return;
    auto corner = [&](int i, int j, int k) {
      return Eigen::Vector3f(g.origin.x() + i * g.width.x(), g.origin.y() + j * g.width.y(),
                             g.origin.z() + k * g.width.z());
    };
    if (g.view == CellView::kBoxes) {
      for (int k = 0; k < n.z(); ++k)
        for (int j = 0; j < n.y(); ++j)
          for (int i = 0; i < n.x(); ++i) {
            const std::size_t idx = i + static_cast<std::size_t>(n.x()) * (j + n.y() * k);
            const Color c = cellColor(g, idx, g.alpha);
            const Eigen::Vector3f lo = corner(i, j, k), hi = corner(i + 1, j + 1, k + 1);
            beginPiece();
            for (int axis = 0; axis < 3; ++axis) {
              int a, b;
              otherAxes(axis, a, b);
              for (int side = 0; side < 2; ++side) {
                Eigen::Vector3f p[4];
                for (int m = 0; m < 4; ++m) {
                  p[m][axis] = side ? hi[axis] : lo[axis];
                  p[m][a] = (m == 1 || m == 2) ? hi[a] : lo[a];
                  p[m][b] = (m >= 2) ? hi[b] : lo[b];
                }
                pushQuad(pieces_src, p, c);
              }
            }
            endPiece(0.5f * (lo + hi), eye);
          }
    } else if (g.view == CellView::kSlice) {
      const int axis = std::clamp(g.slice_axis, 0, 2);
      int a, b;
      otherAxes(axis, a, b);
      const int layer = static_cast<int>(
          std::floor((g.slice_position - g.origin[axis]) / g.width[axis]));
      if (layer < 0 || layer >= n[axis]) return;
      beginPiece();
      Eigen::Vector3f centre = Eigen::Vector3f::Zero();
      for (int u = 0; u < n[a]; ++u)
        for (int v = 0; v < n[b]; ++v) {
          Eigen::Vector3i ijk;
          ijk[axis] = layer;
          ijk[a] = u;
          ijk[b] = v;
          const std::size_t idx =
              ijk.x() + static_cast<std::size_t>(n.x()) * (ijk.y() + n.y() * ijk.z());
          const Color c = cellColor(g, idx, g.alpha);
          Eigen::Vector3f p[4];
          for (int m = 0; m < 4; ++m) {
            p[m][axis] = g.slice_position;
            p[m][a] = g.origin[a] + (u + ((m == 1 || m == 2) ? 1 : 0)) * g.width[a];
            p[m][b] = g.origin[b] + (v + (m >= 2 ? 1 : 0)) * g.width[b];
          }
          pushQuad(pieces_src, p, c);
          centre += 0.25f * (p[0] + p[1] + p[2] + p[3]);
        }
      endPiece(centre / static_cast<float>(n[a] * n[b]), eye);
    }
    if (g.outline) {
      // Cell edges on the six faces of the grid's box.
      const Eigen::Vector3f lo = g.origin;
      const Eigen::Vector3f hi = corner(n.x(), n.y(), n.z());
      for (int axis = 0; axis < 3; ++axis) {
        int a, b;
        otherAxes(axis, a, b);
        for (int side = 0; side < 2; ++side) {
          const float w = side ? hi[axis] : lo[axis];
          for (int u = 0; u <= n[a]; ++u) {
            Eigen::Vector3f p, q;
            p[axis] = q[axis] = w;
            p[a] = q[a] = lo[a] + u * g.width[a];
            p[b] = lo[b];
            q[b] = hi[b];
            translucent.push_back(flat(p, g.outline_color));
            translucent.push_back(flat(q, g.outline_color));
          }
          for (int v = 0; v <= n[b]; ++v) {
            Eigen::Vector3f p, q;
            p[axis] = q[axis] = w;
            p[b] = q[b] = lo[b] + v * g.width[b];
            p[a] = lo[a];
            q[a] = hi[a];
            translucent.push_back(flat(p, g.outline_color));
            translucent.push_back(flat(q, g.outline_color));
          }
        }
      }
    }
  }

  void render(const Scene& scene, int w, int h) {
    width = std::max(w, 1);
    height = std::max(h, 1);
    const float aspect = static_cast<float>(width) / height;

    // Depth range from the bounds of everything drawn.
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    const SphereSet& s = scene.spheres;
    for (std::size_t i = 0; i < s.size(); ++i) {
      grow(lo, hi, s.centre[i], i < s.radius.size() ? s.radius[i] : 0.0f);
    }
    const CellGrid& g = scene.cells;
    if (g.n.minCoeff() > 0 && (g.view != CellView::kHidden || g.outline)) {
      grow(lo, hi, g.origin);
      grow(lo, hi, g.origin + g.width.cwiseProduct(g.n.cast<float>()));
    }
    for (const Segment& e : scene.segments) grow(lo, hi, e.a), grow(lo, hi, e.b);
    for (const Quad& q : scene.quads)
      for (const auto& p : q.corner) grow(lo, hi, p);
    for (const Arrow& a : scene.arrows) grow(lo, hi, a.from), grow(lo, hi, a.to);
    for (const Ribbon& r : scene.ribbons) grow(lo, hi, r.a, r.half_width), grow(lo, hi, r.b, r.half_width);
    const Camera& cam = scene.camera;
    const Eigen::Vector3f eye = eyePosition(cam);
    float near = 0.01f * cam.distance, far = 100.0f * cam.distance;
    if (lo.x() <= hi.x()) {
      const Eigen::Vector3f mid = 0.5f * (lo + hi);
      const float radius = 0.5f * (hi - lo).norm();
      const float d = (mid - eye).norm();
      far = d + radius * 1.01f + 1e-6f;
      near = std::max(d - radius * 1.01f, far * 1e-4f);
    }
    const Eigen::Matrix4f view = viewMatrix(cam);
    const Eigen::Matrix4f proj = perspectiveMatrix(cam.fov_y, aspect, near, far);
    const Eigen::Matrix4f view_proj = proj * view;

    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.Viewport(0, 0, width, height);
    gl.ClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    gl.ClearDepth(1.0);
    gl.DepthMask(GL_TRUE);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);

    drawSpheres(s, view, proj, near);

    // Opaque lines: segments and arrows.
    lines.clear();
    translucent.clear();
    Eigen::Vector3f right, up, back;
    viewBasis(cam, right, up, back);
    for (const Segment& e : scene.segments) {
      auto& dst = e.color.a < 1.0f ? translucent : lines;
      dst.push_back(flat(e.a, e.color));
      dst.push_back(flat(e.b, e.color));
    }
    for (const Arrow& a : scene.arrows) {
      const Eigen::Vector3f d = a.to - a.from;
      const float len = d.norm();
      if (len <= 0.0f) continue;
      lines.push_back(flat(a.from, a.color));
      lines.push_back(flat(a.to, a.color));
      // Arrow head: two strokes back from the tip, in the plane holding the arrow and the view.
      Eigen::Vector3f side = d.cross(back);
      if (side.norm() < 1e-6f * len) side = right * len;
      side = side.normalized() * (0.12f * len);
      const Eigen::Vector3f base = a.to - 0.3f * d;
      lines.push_back(flat(a.to, a.color));
      lines.push_back(flat(base + side, a.color));
      lines.push_back(flat(a.to, a.color));
      lines.push_back(flat(base - side, a.color));
    }
    if (!lines.empty()) {
      gl.LineWidth(std::min(2.0f, max_line_width));
      drawFlat(lines, GL_LINES, view_proj);
      gl.LineWidth(1.0f);
    }
    // Opaque ribbons: each a quad in the plane holding the segment and the direction to the eye.
    lines.clear();
    for (const Ribbon& r : scene.ribbons) {
      const Eigen::Vector3f d = r.b - r.a;
      Eigen::Vector3f side = d.cross(eye - 0.5f * (r.a + r.b));
      const float len = side.norm();
      if (len <= 0.0f) continue;
      side *= r.half_width / len;
      const Eigen::Vector3f p[4] = {r.a - side, r.b - side, r.b + side, r.a + side};
      pushQuad(lines, p, r.color);
    }
    if (!lines.empty()) drawFlat(lines, GL_TRIANGLES, view_proj);

    // Translucent geometry, back to front, no depth writes.
    pieces.clear();
    pieces_src.clear();
    cellGeometry(g, eye);
    for (const Quad& q : scene.quads) {
      beginPiece();
      pushQuad(pieces_src, q.corner, q.color);
      endPiece(0.25f * (q.corner[0] + q.corner[1] + q.corner[2] + q.corner[3]), eye);
    }
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl.DepthMask(GL_FALSE);
    if (!pieces.empty()) {
      std::vector<std::size_t> order(pieces.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        return pieces[x].depth > pieces[y].depth;
      });
      std::vector<FlatVertex> sorted;
      sorted.reserve(pieces_src.size());
      for (std::size_t k : order) {
        const Piece& p = pieces[k];
        sorted.insert(sorted.end(), pieces_src.begin() + p.first,
                      pieces_src.begin() + p.first + p.count);
      }
      drawFlat(sorted, GL_TRIANGLES, view_proj);
    }
    drawFlat(translucent, GL_LINES, view_proj);

    // Overlay in pixels, y down.
    overlay.clear();
    buildOverlay(scene.overlay, width, height, overlay);
    if (!overlay.empty()) {
      gl.Disable(GL_DEPTH_TEST);
      Eigen::Matrix4f ortho = Eigen::Matrix4f::Identity();
      ortho(0, 0) = 2.0f / width;
      ortho(0, 3) = -1.0f;
      ortho(1, 1) = -2.0f / height;
      ortho(1, 3) = 1.0f;
      drawFlat(overlay, GL_TRIANGLES, ortho);
      gl.Enable(GL_DEPTH_TEST);
    }
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
  }

  void readPixels(Image& image) {
    image.width = width;
    image.height = height;
    image.rgb.resize(static_cast<std::size_t>(width) * height * 3);
    std::vector<std::uint8_t> raw(image.rgb.size());
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
    const std::size_t row = static_cast<std::size_t>(width) * 3;
    for (int y = 0; y < height; ++y) {
      std::memcpy(image.rgb.data() + y * row, raw.data() + (height - 1 - y) * row, row);
    }
  }
};

Renderer::Renderer(GlContext& context) : impl_(std::make_unique<Impl>(context)) {}
Renderer::~Renderer() = default;

void Renderer::render(const Scene& scene) {
  render(scene, impl_->context.width(), impl_->context.height());
}

void Renderer::render(const Scene& scene, int width, int height) {
  impl_->render(scene, width, height);
}

void Renderer::readPixels(Image& image) { impl_->readPixels(image); }

void Renderer::setOcclusionCulling(bool on) { impl_->cull = on; }
std::size_t Renderer::spheresDrawn() const { return impl_->last_drawn; }

std::string Renderer::description() const {
  auto str = [this](GLenum e) {
    const GLubyte* s = impl_->gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

}  // namespace qs::render
