#include "app/gui/gl.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace qs::app {

template <class F>
static void load(render::GlContext& c, F& f, const char* name) {
  f = reinterpret_cast<F>(c.procAddress(name));
  if (!f) throw std::runtime_error(std::string("the window's GL context lacks ") + name);
}

GuiGl loadGuiGl(render::GlContext& c) {
  GuiGl gl;
  load(c, gl.GenTextures, "glGenTextures");
  load(c, gl.DeleteTextures, "glDeleteTextures");
  load(c, gl.BindTexture, "glBindTexture");
  load(c, gl.TexImage2D, "glTexImage2D");
  load(c, gl.TexParameteri, "glTexParameteri");
  load(c, gl.CopyTexSubImage2D, "glCopyTexSubImage2D");
  load(c, gl.BindFramebuffer, "glBindFramebuffer");
  load(c, gl.Viewport, "glViewport");
  load(c, gl.ClearColor, "glClearColor");
  load(c, gl.Clear, "glClear");
  load(c, gl.ReadBuffer, "glReadBuffer");
  load(c, gl.PixelStorei, "glPixelStorei");
  load(c, gl.ReadPixels, "glReadPixels");
  load(c, gl.Finish, "glFinish");
  return gl;
}

void copyViewToTexture(const GuiGl& gl, ViewTexture& tex, int width, int height) {
  if (tex.id == 0) gl.GenTextures(1, &tex.id);
  gl.BindTexture(GL_TEXTURE_2D, tex.id);
  if (width > tex.width || height > tex.height) {
    tex.width = width;
    tex.height = height;
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.CopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, width, height);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  tex.used_w = width;
  tex.used_h = height;
}

void freeViewTexture(const GuiGl& gl, ViewTexture& tex) {
  if (tex.id != 0) gl.DeleteTextures(1, &tex.id);
  tex = ViewTexture{};
}

void readBackBuffer(const GuiGl& gl, int width, int height, render::Image& image) {
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<std::size_t>(width) * height * 3);
  std::vector<std::uint8_t> raw(image.rgb.size());
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::memcpy(image.rgb.data() + y * row, raw.data() + (height - 1 - y) * row, row);
  }
}

}  // namespace qs::app
