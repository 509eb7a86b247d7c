#include "render/canvas.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "render/font.h"

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb/stb_truetype.h>

namespace qs::render {

// Rows of the bitmap font's 16 above its baseline (the X11 8x16 font's ascent).
static constexpr int kBitmapAscent = 12;

// ---- fonts ----------------------------------------------------------------------------------------

struct Font::TrueType {
  std::vector<unsigned char> data;  // the .ttf file, which stbtt reads in place
  stbtt_fontinfo info;
  int ascent = 0, descent = 0, line_gap = 0;  // font units (descent < 0)
};

Font::Font(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  auto tt = std::make_unique<TrueType>();
  tt->data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (tt->data.empty()) return;
  const int offset = stbtt_GetFontOffsetForIndex(tt->data.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&tt->info, tt->data.data(), offset)) return;
  stbtt_GetFontVMetrics(&tt->info, &tt->ascent, &tt->descent, &tt->line_gap);
  tt_ = std::move(tt);
}

Font::~Font() = default;

int Font::bitmapScale(float px) const {
  return std::max(1, static_cast<int>(std::lround(px / kFontHeight)));
}

Font::SizeCache& Font::sizeCache(float px) {
  const int key = std::max(1, static_cast<int>(std::lround(4.0f * px)));
  auto [it, added] = sizes_.try_emplace(key);
  SizeCache& c = it->second;
  if (added) {
    if (tt_) {
      c.scale = stbtt_ScaleForMappingEmToPixels(&tt_->info, key / 4.0f);
      c.ascent = std::ceil(tt_->ascent * c.scale);
      c.descent = std::ceil(-tt_->descent * c.scale);
    } else {
      c.scale = static_cast<float>(bitmapScale(px));
      c.ascent = static_cast<float>(kBitmapAscent * bitmapScale(px));
      c.descent = static_cast<float>((kFontHeight - kBitmapAscent) * bitmapScale(px));
    }
  }
  return c;
}

float Font::lineHeight(float px) const {
  if (!tt_) return static_cast<float>(kFontHeight * bitmapScale(px));
  const float scale = stbtt_ScaleForMappingEmToPixels(&tt_->info, std::lround(4.0f * px) / 4.0f);
  return std::ceil(tt_->ascent * scale) + std::ceil(-tt_->descent * scale);
}

float Font::kern(const SizeCache& cache, std::uint32_t a, std::uint32_t b) const {
  if (!tt_) return 0.0f;
  return cache.scale * stbtt_GetCodepointKernAdvance(&tt_->info, static_cast<int>(a), static_cast<int>(b));
}

const Font::Glyph& Font::glyph(SizeCache& cache, std::uint32_t cp, float px) {
  auto [it, added] = cache.glyphs.try_emplace(cp);
  Glyph& g = it->second;
  if (!added) return g;
  if (tt_) {
    int index = stbtt_FindGlyphIndex(&tt_->info, static_cast<int>(cp));
    if (index == 0 && cp != ' ') index = stbtt_FindGlyphIndex(&tt_->info, '?');
    int advance = 0, bearing = 0;
    stbtt_GetGlyphHMetrics(&tt_->info, index, &advance, &bearing);
    g.advance = advance * cache.scale;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetGlyphBitmapBox(&tt_->info, index, cache.scale, cache.scale, &x0, &y0, &x1, &y1);
    g.w = std::max(0, x1 - x0);
    g.h = std::max(0, y1 - y0);
    g.x0 = x0;
    g.y0 = y0;
    g.coverage.assign(static_cast<std::size_t>(g.w) * g.h, 0);
    if (g.w > 0 && g.h > 0) {
      stbtt_MakeGlyphBitmap(&tt_->info, g.coverage.data(), g.w, g.h, g.w, cache.scale, cache.scale, index);
    }
    return g;
  }
  // The bitmap font: the 8x16 cell scaled by a whole number, its top at the line's top.
  const int s = bitmapScale(px);
  const char ch = cp == 0xA0 ? ' ' : (cp < 0x80 ? static_cast<char>(cp) : '?');
  const unsigned char* rows = glyphRows(ch);
  g.w = kFontWidth * s;
  g.h = kFontHeight * s;
  g.x0 = 0;
  g.y0 = -kBitmapAscent * s;
  g.advance = static_cast<float>(kFontWidth * s);
  g.coverage.assign(static_cast<std::size_t>(g.w) * g.h, 0);
  for (int y = 0; y < g.h; ++y) {
    for (int x = 0; x < g.w; ++x) {
      if (rows[y / s] & (0x80u >> (x / s))) g.coverage[static_cast<std::size_t>(y) * g.w + x] = 255;
    }
  }
  return g;
}

TextBox Font::measure(std::string_view utf8, float px) {
  const SizeCache& cache = sizeCache(px);
  float left = 0.0f, right = 0.0f, top = 0.0f, bottom = cache.ascent + cache.descent;
  layout(utf8, px, [&](const Glyph& g, float pen, float ascent) {
    right = std::max(right, pen + g.advance);
    if (g.w == 0 || g.h == 0) return;
    // The ink lands on whole pixels from floor(pen) + x0 (see Canvas::text).
    const float ink_x = std::floor(pen) + g.x0;
    left = std::min(left, ink_x);
    right = std::max(right, ink_x + g.w);
    top = std::min(top, ascent + g.y0);
    bottom = std::max(bottom, ascent + g.y0 + g.h);
  });
  TextBox b;
  b.width = std::ceil(right - left);
  b.height = bottom - top;
  b.baseline = cache.ascent - top;
  return b;
}

std::uint32_t nextCodepoint(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
  if (extra == 0) {
    ++i;
    return c;
  }
  if (extra < 0 || i + extra >= s.size()) {
    ++i;
    return 0xFFFD;
  }
  std::uint32_t cp = c & (0x3F >> extra);
  for (int k = 1; k <= extra; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) {
      ++i;
      return 0xFFFD;
    }
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  i += extra + 1;
  return cp;
}

std::vector<std::string> wrapText(Font& font, std::string_view text, float px, float max_width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find(' ', i);
    if (j == std::string_view::npos) j = text.size();
    const std::string_view word = text.substr(i, j - i);
    i = j + 1;
    if (word.empty()) continue;
    std::string candidate = line.empty() ? std::string(word) : line + " " + std::string(word);
    if (!line.empty() && font.measure(candidate, px).width > max_width) {
      lines.push_back(std::move(line));
      candidate = std::string(word);
    }
    line = std::move(candidate);
  }
  if (!line.empty()) lines.push_back(std::move(line));
  return lines;
}

// ---- the canvas -----------------------------------------------------------------------------------

void Canvas::setClip(const PixelRect& clip) {
  clip_ = clip;
  clipped_ = true;
}

void Canvas::clearClip() { clipped_ = false; }

Canvas::Bounds Canvas::bounds(float x0, float y0, float x1, float y1) const {
  float cx0 = 0.0f, cy0 = 0.0f, cx1 = static_cast<float>(image_.width), cy1 = static_cast<float>(image_.height);
  if (clipped_) {
    cx0 = std::max(cx0, clip_.x);
    cy0 = std::max(cy0, clip_.y);
    cx1 = std::min(cx1, clip_.right());
    cy1 = std::min(cy1, clip_.bottom());
  }
  Bounds b;
  b.x0 = static_cast<int>(std::floor(std::max(x0, cx0)));
  b.y0 = static_cast<int>(std::floor(std::max(y0, cy0)));
  b.x1 = static_cast<int>(std::ceil(std::min(x1, cx1)));
  b.y1 = static_cast<int>(std::ceil(std::min(y1, cy1)));
  // A clip edge inside a pixel keeps that pixel out.
  b.x0 = std::max(b.x0, static_cast<int>(std::ceil(cx0)));
  b.y0 = std::max(b.y0, static_cast<int>(std::ceil(cy0)));
  b.x1 = std::min(b.x1, static_cast<int>(std::floor(cx1)));
  b.y1 = std::min(b.y1, static_cast<int>(std::floor(cy1)));
  return b;
}

void Canvas::blend(int x, int y, float coverage, const Color& c) {
  const float a = std::clamp(coverage, 0.0f, 1.0f) * c.a;
  if (a <= 0.0f) return;
  std::uint8_t* p = image_.rgb.data() + 3 * (static_cast<std::size_t>(y) * image_.width + x);
  const float rgb[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k) {
    const float v = p[k] + a * (255.0f * std::clamp(rgb[k], 0.0f, 1.0f) - p[k]);
    p[k] = static_cast<std::uint8_t>(v + 0.5f);  // v in [0, 255]
  }
}

void Canvas::fill(const Color& c) {
  const Color opaque = {c.r, c.g, c.b, 1.0f};
  fillRect({0.0f, 0.0f, static_cast<float>(image_.width), static_cast<float>(image_.height)}, opaque);
}

void Canvas::fillRect(const PixelRect& r, const Color& c) {
  // Whole pixels whose centres lie inside the rectangle.
  const Bounds b = bounds(std::round(r.x), std::round(r.y), std::round(r.right()), std::round(r.bottom()));
  if (c.a < 1.0f) {
    for (int y = b.y0; y < b.y1; ++y) {
      for (int x = b.x0; x < b.x1; ++x) blend(x, y, 1.0f, c);
    }
    return;
  }
  // Opaque: the colour written as it is.
  const std::uint8_t rgb[3] = {static_cast<std::uint8_t>(255.0f * std::clamp(c.r, 0.0f, 1.0f) + 0.5f),
                               static_cast<std::uint8_t>(255.0f * std::clamp(c.g, 0.0f, 1.0f) + 0.5f),
                               static_cast<std::uint8_t>(255.0f * std::clamp(c.b, 0.0f, 1.0f) + 0.5f)};
  for (int y = b.y0; y < b.y1; ++y) {
    std::uint8_t* p = image_.rgb.data() + 3 * (static_cast<std::size_t>(y) * image_.width + b.x0);
    for (int x = b.x0; x < b.x1; ++x, p += 3) {
      p[0] = rgb[0];
      p[1] = rgb[1];
      p[2] = rgb[2];
    }
  }
}

void Canvas::strokeRect(const PixelRect& r, float w, const Color& c) {
  fillRect({r.x, r.y, r.w, w}, c);
  fillRect({r.x, r.bottom() - w, r.w, w}, c);
  fillRect({r.x, r.y + w, w, r.h - 2.0f * w}, c);
  fillRect({r.right() - w, r.y + w, w, r.h - 2.0f * w}, c);
}

namespace {

// Distance from (px, py) to the segment a-b.
float segmentDistance(float px, float py, float ax, float ay, float bx, float by) {
  const float dx = bx - ax, dy = by - ay;
  const float len2 = dx * dx + dy * dy;
  float t = len2 > 0.0f ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  const float ex = px - (ax + t * dx), ey = py - (ay + t * dy);
  return std::sqrt(ex * ex + ey * ey);
}

}  // namespace

void Canvas::line(float x0, float y0, float x1, float y1, float w, const Color& c) {
  const float r = 0.5f * w + 0.5f;
  const Bounds b = bounds(std::min(x0, x1) - r, std::min(y0, y1) - r, std::max(x0, x1) + r, std::max(y0, y1) + r);
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const float d = segmentDistance(x + 0.5f, y + 0.5f, x0, y0, x1, y1);
      blend(x, y, r - d, c);
    }
  }
}

void Canvas::polyline(const float* xy, std::size_t n, float w, const Color& c) {
  if (n == 0) return;
  if (n == 1) {
    disc(xy[0], xy[1], 0.5f * w, c);
    return;
  }
  const float r = 0.5f * w + 0.5f;
  float lo_x = xy[0], hi_x = xy[0], lo_y = xy[1], hi_y = xy[1];
  for (std::size_t i = 1; i < n; ++i) {
    lo_x = std::min(lo_x, xy[2 * i]);
    hi_x = std::max(hi_x, xy[2 * i]);
    lo_y = std::min(lo_y, xy[2 * i + 1]);
    hi_y = std::max(hi_y, xy[2 * i + 1]);
  }
  const Bounds box = bounds(lo_x - r, lo_y - r, hi_x + r, hi_y + r);
  if (box.x1 <= box.x0 || box.y1 <= box.y0) return;
  const int bw = box.x1 - box.x0;
  scratch_.assign(static_cast<std::size_t>(bw) * (box.y1 - box.y0), 0.0f);
  // Each segment raises the coverage of the pixels near it; the union is blended once.
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const float ax = xy[2 * i], ay = xy[2 * i + 1], bx = xy[2 * i + 2], by = xy[2 * i + 3];
    const Bounds b = bounds(std::min(ax, bx) - r, std::min(ay, by) - r, std::max(ax, bx) + r, std::max(ay, by) + r);
    for (int y = b.y0; y < b.y1; ++y) {
      float* row = scratch_.data() + static_cast<std::size_t>(y - box.y0) * bw - box.x0;
      for (int x = b.x0; x < b.x1; ++x) {
        const float cov = r - segmentDistance(x + 0.5f, y + 0.5f, ax, ay, bx, by);
        row[x] = std::max(row[x], cov);
      }
    }
  }
  for (int y = box.y0; y < box.y1; ++y) {
    const float* row = scratch_.data() + static_cast<std::size_t>(y - box.y0) * bw - box.x0;
    for (int x = box.x0; x < box.x1; ++x) {
      if (row[x] > 0.0f) blend(x, y, row[x], c);
    }
  }
}

void Canvas::disc(float cx, float cy, float radius, const Color& c) {
  const float r = radius + 0.5f;
  const Bounds b = bounds(cx - r, cy - r, cx + r, cy + r);
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const float dx = x + 0.5f - cx, dy = y + 0.5f - cy;
      blend(x, y, r - std::sqrt(dx * dx + dy * dy), c);
    }
  }
}

void Canvas::triangle(float ax, float ay, float bx, float by, float cx, float cy, const Color& c) {
  const float area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  if (area == 0.0f) return;
  const float s = area > 0.0f ? 1.0f : -1.0f;
  // Signed distance of a pixel centre inside each edge; coverage from the nearest edge.
  auto edge = [s](float px, float py, float x0, float y0, float x1, float y1) {
    const float ex = x1 - x0, ey = y1 - y0;
    const float len = std::sqrt(ex * ex + ey * ey);
    return s * (ex * (py - y0) - ey * (px - x0)) / len;
  };
  const Bounds b = bounds(std::min({ax, bx, cx}) - 1.0f, std::min({ay, by, cy}) - 1.0f,
                          std::max({ax, bx, cx}) + 1.0f, std::max({ay, by, cy}) + 1.0f);
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      const float px = x + 0.5f, py = y + 0.5f;
      const float d = std::min({edge(px, py, ax, ay, bx, by), edge(px, py, bx, by, cx, cy), edge(px, py, cx, cy, ax, ay)});
      blend(x, y, d + 0.5f, c);
    }
  }
}

float Canvas::text(float x, float y, std::string_view utf8, float px, const Color& c) {
  const TextBox box = font_.measure(utf8, px);
  // Whole-pixel origin: glyph coverage is rasterised on the pixel grid.
  float left = 0.0f;
  font_.layout(utf8, px, [&](const Font::Glyph& g, float pen, float) {
    if (g.w > 0 && g.h > 0) left = std::min(left, std::floor(pen) + g.x0);
  });
  const int ox = static_cast<int>(std::round(x - left));
  const int oy = static_cast<int>(std::round(y + box.baseline));
  font_.layout(utf8, px, [&](const Font::Glyph& g, float pen, float) {
    if (g.w == 0 || g.h == 0) return;
    const int gx = ox + static_cast<int>(std::floor(pen)) + g.x0;
    const int gy = oy + g.y0;
    const Bounds b = bounds(static_cast<float>(gx), static_cast<float>(gy), static_cast<float>(gx + g.w),
                            static_cast<float>(gy + g.h));
    for (int yy = b.y0; yy < b.y1; ++yy) {
      const std::uint8_t* row = g.coverage.data() + static_cast<std::size_t>(yy - gy) * g.w - gx;
      for (int xx = b.x0; xx < b.x1; ++xx) {
        if (row[xx]) blend(xx, yy, row[xx] / 255.0f, c);
      }
    }
  });
  return box.width;
}

}  // namespace qs::render
