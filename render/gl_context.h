// The only thing render/ knows of whoever made the GL context (a GLFW window, an OSMesa buffer,
// later EGL): make it current, load GL entry points through its own proc-address function, its
// size, and end a frame. One binary carries several context kinds, and libOSMesa exports its own
// gl* symbols, so render/ calls GL only through pointers loaded from the current context.
#pragma once

namespace qs::render {

using GlProc = void (*)();

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void makeCurrent() = 0;
  // Address of a GL entry point of this context (nullptr if absent).
  virtual GlProc procAddress(const char* name) = 0;
  // Drawable size in pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Finishes the frame (swap buffers for a window; glFinish for an off-screen buffer).
  virtual void endFrame() = 0;
};

}  // namespace qs::render
