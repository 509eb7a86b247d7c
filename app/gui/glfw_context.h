// A GlContext on a GLFW window: OpenGL 3.3 core, forward compatible, double buffered. The window
// owns the context; make it current on the thread that draws. GL entry points come from
// glfwGetProcAddress (the window's own GLX/EGL loader), never from linked gl* symbols.
#pragma once

#include <memory>
#include <string>

#include "render/gl_context.h"

struct GLFWwindow;

namespace qs::app {

class GlfwContext final : public render::GlContext {
 public:
  // Opens a window of width x height screen units titled `title`; throws std::runtime_error if
  // GLFW or the GL 3.3 core context cannot be created (e.g. no display). Calls glfwInit.
  GlfwContext(int width, int height, const std::string& title);
  ~GlfwContext() override;
  GlfwContext(const GlfwContext&) = delete;
  GlfwContext& operator=(const GlfwContext&) = delete;

  void makeCurrent() override;
  render::GlProc procAddress(const char* name) override;
  // Framebuffer size in pixels (may differ from the window size on high-DPI screens).
  int width() const override;
  int height() const override;
  void endFrame() override;  // swaps buffers

  GLFWwindow* window() const { return window_; }
  bool shouldClose() const;
  // Sync to the display's refresh (1) or draw as fast as possible (0).
  void setSwapInterval(int interval);

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace qs::app
