#include "app/headless/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace qs::app {

OsMesaContext::OsMesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::runtime_error("OSMesa: bad size");
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx == nullptr) {
    throw std::runtime_error("OSMesa: could not create an OpenGL 3.3 core context");
  }
  context_ = ctx;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  makeCurrent();
}

OsMesaContext::~OsMesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsMesaContext::makeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
  }
}

render::GlProc OsMesaContext::procAddress(const char* name) {
  return reinterpret_cast<render::GlProc>(OSMesaGetProcAddress(name));
}

void OsMesaContext::endFrame() {
  using Finish = void (*)();
  auto finish = reinterpret_cast<Finish>(OSMesaGetProcAddress("glFinish"));
  if (finish) finish();
}

void OsMesaContext::readRgb(render::Image& image) const {
  image.width = width_;
  image.height = height_;
  image.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = buffer_.data() + static_cast<std::size_t>(height_ - 1 - y) * width_ * 4;
    std::uint8_t* dst = image.rgb.data() + static_cast<std::size_t>(y) * width_ * 3;
    for (int x = 0; x < width_; ++x) {
      dst[3 * x + 0] = src[4 * x + 0];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

}  // namespace qs::app
