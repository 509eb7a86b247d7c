// A GlContext on an off-screen OSMesa buffer (no display needed): OpenGL 3.3 core profile on
// Mesa's llvmpipe, an RGBA8 colour buffer with a 24-bit depth buffer, entry points from
// OSMesaGetProcAddress. Same tiny shape as every context: create with a size, make current,
// free. An EGL context can be added beside it without touching render/.
#pragma once

#include "render/gl_context.h"
#include "render/image.h"

#include <cstdint>
#include <vector>

namespace qs::app {

class OsMesaContext final : public render::GlContext {
 public:
  // Creates the context and makes it current. Throws std::runtime_error if OSMesa cannot give a
  // 3.3 core context.
  OsMesaContext(int width, int height);
  ~OsMesaContext() override;
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void makeCurrent() override;
  render::GlProc procAddress(const char* name) override;
  int width() const override { return width_; }
  int height() const override { return height_; }
  // glFinish: the buffer holds the finished frame afterwards.
  void endFrame() override;

  // The buffer as RGB, rows top down (call after endFrame).
  void readRgb(render::Image& image) const;

 private:
  void* context_ = nullptr;  // OSMesaContext
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;  // RGBA, row 0 = bottom (OSMesa's default)
};

}  // namespace qs::app
