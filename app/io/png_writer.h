// PNG files through stb_image_write, written whole: to "PATH.tmp" first, then renamed, so a
// reader (a movie encoder, a file browser) never sees half a frame.
#pragma once

#include <string>

#include "render/image.h"

namespace qs::app {

// Writes the RGB image as PNG. Throws std::runtime_error naming the path on failure.
void writePng(const std::string& path, const render::Image& image);

}  // namespace qs::app
