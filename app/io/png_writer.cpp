#include "app/io/png_writer.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace qs::app {

void writePng(const std::string& path, const render::Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::runtime_error("PNG " + path + ": empty or malformed image");
  }
  const std::string tmp = path + ".tmp";
  if (!stbi_write_png(tmp.c_str(), image.width, image.height, 3, image.rgb.data(),
                      image.width * 3)) {
    std::remove(tmp.c_str());
    throw std::runtime_error("PNG " + path + ": could not write");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("PNG " + path + ": could not rename: " + ec.message());
  }
}

}  // namespace qs::app
