#include "render/gl_api.h"

namespace qs::render {

bool loadGlApi(GlContext& context, GlApi& gl, std::string* missing) {
#define QS_GL_LOAD(type, name)                                              \
  gl.name = reinterpret_cast<type>(context.procAddress("gl" #name));        \
  if (gl.name == nullptr) {                                                 \
    if (missing) *missing = "gl" #name;                                     \
    return false;                                                           \
  }
  QS_GL_FUNCTIONS(QS_GL_LOAD)
#undef QS_GL_LOAD
  return true;
}

}  // namespace qs::render
