#include "app/gui/glfw_context.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <stdexcept>

namespace qs::app {

static std::string glfwErrorText() {
  const char* text = nullptr;
  const int code = glfwGetError(&text);
  if (code == GLFW_NO_ERROR) return "unknown error";
  return text ? text : "error " + std::to_string(code);
}

GlfwContext::GlfwContext(int width, int height, const std::string& title) {
  if (!glfwInit()) {
    throw std::runtime_error("cannot start GLFW (is there a display? DISPLAY is '" +
                             std::string(getenv("DISPLAY") ? getenv("DISPLAY") : "") +
                             "'): " + glfwErrorText());
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = glfwErrorText();
    glfwTerminate();
    throw std::runtime_error("cannot open an OpenGL 3.3 core window: " + why);
  }
  glfwMakeContextCurrent(window_);
}

GlfwContext::~GlfwContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::makeCurrent() { glfwMakeContextCurrent(window_); }

render::GlProc GlfwContext::procAddress(const char* name) {
  return reinterpret_cast<render::GlProc>(glfwGetProcAddress(name));
}

int GlfwContext::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GlfwContext::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

void GlfwContext::endFrame() { glfwSwapBuffers(window_); }

bool GlfwContext::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }

void GlfwContext::setSwapInterval(int interval) { glfwSwapInterval(interval); }

}  // namespace qs::app
