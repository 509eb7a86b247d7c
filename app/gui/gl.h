// The few GL entry points the window itself calls (the 3-D view's texture, clearing, reading the
// whole window back for a screenshot), loaded through the window context's own proc-address
// function like everything render/ calls. Dear ImGui's OpenGL3 backend loads its own.
#pragma once

#include <GL/glcorearb.h>

#include "render/gl_context.h"
#include "render/image.h"

namespace qs::app {

struct GuiGl {
  PFNGLGENTEXTURESPROC GenTextures = nullptr;
  PFNGLDELETETEXTURESPROC DeleteTextures = nullptr;
  PFNGLBINDTEXTUREPROC BindTexture = nullptr;
  PFNGLTEXIMAGE2DPROC TexImage2D = nullptr;
  PFNGLTEXPARAMETERIPROC TexParameteri = nullptr;
  PFNGLCOPYTEXSUBIMAGE2DPROC CopyTexSubImage2D = nullptr;
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
  PFNGLVIEWPORTPROC Viewport = nullptr;
  PFNGLCLEARCOLORPROC ClearColor = nullptr;
  PFNGLCLEARPROC Clear = nullptr;
  PFNGLREADBUFFERPROC ReadBuffer = nullptr;
  PFNGLPIXELSTOREIPROC PixelStorei = nullptr;
  PFNGLREADPIXELSPROC ReadPixels = nullptr;
  PFNGLFINISHPROC Finish = nullptr;
};

// Loads them from the current context; throws std::runtime_error naming a missing one.
GuiGl loadGuiGl(render::GlContext& context);

// A texture of at least width x height holding the 3-D view, copied out of the back buffer's
// lower-left corner after the renderer drew there (the renderer draws into framebuffer 0).
struct ViewTexture {
  GLuint id = 0;
  int width = 0, height = 0;       // allocated size
  int used_w = 0, used_h = 0;      // size of the last copy
};
void copyViewToTexture(const GuiGl& gl, ViewTexture& tex, int width, int height);
void freeViewTexture(const GuiGl& gl, ViewTexture& tex);

// Reads the whole back buffer (width x height) as an RGB image, rows top down.
void readBackBuffer(const GuiGl& gl, int width, int height, render::Image& image);

}  // namespace qs::app
