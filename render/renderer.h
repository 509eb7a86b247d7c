// The renderer: draws a Scene (scene.h) into the framebuffer of a GL context that someone else
// created and made current (a window, an OSMesa buffer). It owns only GL objects; every GL call
// goes through entry points loaded from that context (gl_api.h).
//
// Spheres are ray-cast impostors: one camera-facing quad per sphere (instanced triangle strip),
// sized to the sphere's silhouette cone, r d / sqrt(d^2 - r^2) at the centre's distance d; the
// fragment shader intersects the eye ray with the sphere, discards misses, and writes the hit's
// depth, so spheres intersect each other and everything else correctly. Shading is a headlight:
// colour * (ambient + (1 - ambient) n.l) with l towards the eye, so the pixel over a sphere's
// centre shows its map colour unchanged. On llvmpipe this beat a 3-D mesh per sphere
// (bench/render_bench, docs/performance.md).
//
// Order: opaque spheres, opaque lines, arrows and ribbons (the force network), then translucent
// cells, walls and grid lines back to front without depth writes, then the overlay (colour bar,
// legend, text, time strip) in pixels. Scalars map to colours on the CPU through render/colormap.h.
#pragma once

#include <memory>
#include <string>

#include "render/gl_context.h"
#include "render/image.h"
#include "render/scene.h"

namespace qs::render {

class Renderer {
 public:
  // The context must be current. Throws std::runtime_error if an entry point is missing or a
  // shader does not compile (the message says which).
  explicit Renderer(GlContext& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the scene over the whole drawable (the context's width and height).
  void render(const Scene& scene);
  // Draws into a viewport of the given size (for windows whose framebuffer differs from the
  // context's nominal size).
  void render(const Scene& scene, int width, int height);

  // Reads the current framebuffer's colour (size of the last render) as RGB, rows top down.
  void readPixels(Image& image);

  // Occlusion culling of hidden spheres on the CPU (render/sphere_cull.h); on by default. The
  // image is the same either way; only the time differs.
  void setOcclusionCulling(bool on);
  // Spheres sent to GL in the last render (after culling).
  std::size_t spheresDrawn() const;

  // GL_RENDERER and GL_VERSION strings of the context.
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace qs::render
