// The overlay as flat geometry in pixels (x right, y down from the top-left corner): text from
// the bitmap font, the colour bar with its name, unit and range, the type legend, the simulated
// time and the time-history strip. Pure CPU; the renderer draws the triangles it returns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/scene.h"

namespace qs::render {

struct FlatVertex {
  float x, y, z;
  std::uint8_t r, g, b, a;
};

// Triangle list appending helpers (pixels or world units alike).
void pushRect(std::vector<FlatVertex>& out, float x0, float y0, float x1, float y1,
              const Color& c);
// Text with its top-left at (x, y), font pixels of size `scale`; returns the width in pixels.
float pushText(std::vector<FlatVertex>& out, float x, float y, const std::string& text,
               int scale, const Color& c);
inline float textWidth(const std::string& text, int scale) {
  return static_cast<float>(text.size() * 8 * scale);
}

// Compact number for labels: "0", "12.5", "-0.0031", "1.25e+05".
std::string formatNumber(double v);

// All overlay triangles for a view of the given size.
void buildOverlay(const Overlay& overlay, int width, int height, std::vector<FlatVertex>& out);

}  // namespace qs::render
