// The GL entry points the renderer uses, loaded by name through the current context's own
// proc-address function (GlContext::procAddress). No GL symbol is linked: one binary carries a
// window and an OSMesa buffer, and libOSMesa exports gl* symbols of its own, so every call goes
// through a pointer of the context it was loaded from. Types and enums come from glcorearb.h.
#pragma once

#include <GL/glcorearb.h>

#include <string>

#include "render/gl_context.h"

namespace qs::render {

// X(type, name): the member `name` holds gl<name>.
#define QS_GL_FUNCTIONS(X)                                   \
  X(PFNGLGETSTRINGPROC, GetString)                           \
  X(PFNGLGETERRORPROC, GetError)                             \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                       \
  X(PFNGLGETFLOATVPROC, GetFloatv)                           \
  X(PFNGLVIEWPORTPROC, Viewport)                             \
  X(PFNGLCLEARCOLORPROC, ClearColor)                         \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                         \
  X(PFNGLCLEARPROC, Clear)                                   \
  X(PFNGLENABLEPROC, Enable)                                 \
  X(PFNGLDISABLEPROC, Disable)                               \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                           \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)           \
  X(PFNGLDEPTHMASKPROC, DepthMask)                           \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                           \
  X(PFNGLLINEWIDTHPROC, LineWidth)                           \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                   \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                       \
  X(PFNGLREADPIXELSPROC, ReadPixels)                         \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                         \
  X(PFNGLFINISHPROC, Finish)                                 \
  X(PFNGLFLUSHPROC, Flush)                                   \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)               \
  X(PFNGLCREATESHADERPROC, CreateShader)                     \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                     \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                   \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                       \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)             \
  X(PFNGLDELETESHADERPROC, DeleteShader)                     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                   \
  X(PFNGLATTACHSHADERPROC, AttachShader)                     \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)         \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                       \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)           \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                   \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)         \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)             \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                           \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                           \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                           \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)               \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)               \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)         \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                         \
  X(PFNGLBUFFERDATAPROC, BufferData)                         \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                   \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                   \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)       \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)       \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                         \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)

struct GlApi {
#define QS_GL_MEMBER(type, name) type name = nullptr;
  QS_GL_FUNCTIONS(QS_GL_MEMBER)
#undef QS_GL_MEMBER
};

// Loads every entry point from the context (which must be current). Returns false and names the
// first missing function in `missing` if one is absent.
bool loadGlApi(GlContext& context, GlApi& gl, std::string* missing = nullptr);

}  // namespace qs::render
