#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/font.h"

namespace qs::render {

namespace {

std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

const Color kShadow = {0.0f, 0.0f, 0.0f, 0.75f};
const Color kPanel = {0.0f, 0.0f, 0.0f, 0.45f};
const Color kFrame = {0.85f, 0.85f, 0.85f, 0.9f};

// Text with a one-pixel dark shadow so it reads over bright spheres too.
float shadowText(std::vector<FlatVertex>& out, float x, float y, const std::string& s, int scale,
                 const Color& c) {
  pushText(out, x + scale, y + scale, s, scale, kShadow);
  return pushText(out, x, y, s, scale, c);
}

void pushFrame(std::vector<FlatVertex>& out, float x0, float y0, float x1, float y1, float w,
               const Color& c) {
  pushRect(out, x0 - w, y0 - w, x1 + w, y0, c);
  pushRect(out, x0 - w, y1, x1 + w, y1 + w, c);
  pushRect(out, x0 - w, y0, x0, y1, c);
  pushRect(out, x1, y0, x1 + w, y1, c);
}

FlatVertex flatPixel(float x, float y, const Color& c) {
  return {x, y, 0.0f, toByte(c.r), toByte(c.g), toByte(c.b), toByte(c.a)};
}

std::string withUnit(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " (" + unit + ")";
}

void colorBar(const Overlay& o, int width, int height, int s, std::vector<FlatVertex>& out) {
  const ColorBar& bar = o.bar;
  const float bar_w = 16.0f * s;
  const float bar_h = std::round(0.45f * height);
  const float label_w = 10.0f * 8 * s;
  const float x0 = width - 12.0f * s - label_w - bar_w;
  const float x1 = x0 + bar_w;
  const float y0 = 16.0f * s + 2 * 20.0f * s;
  const float y1 = y0 + bar_h;
  // Title lines above the bar, right-aligned to the view's edge.
  const float right = width - 10.0f * s;
  shadowText(out, right - textWidth(bar.name, s), y0 - 2 * 20.0f * s, bar.name, s, o.text_color);
  const std::string unit = bar.unit.empty() ? std::string() : "[" + bar.unit + "]";
  shadowText(out, right - textWidth(unit, s), y0 - 20.0f * s, unit, s, o.text_color);
  // The bar: one band per table entry, highest value at the top.
  const int n = kColorMapSize;
  for (int i = 0; i < n; ++i) {
    const float ya = y1 - bar_h * (i + 1) / n;
    const float yb = y1 - bar_h * i / n;
    pushRect(out, x0, ya, x1, yb, mapColor(bar.scale.map, (i + 0.5) / n));
  }
  pushFrame(out, x0, y0, x1, y1, static_cast<float>(s), kFrame);
  // Clipped ends: a triangle of the end colour beyond the bar, pointing away from it.
  const float tip = 0.9f * bar_w;
  auto triangle = [&](float base_y, float tip_y, const Color& c) {
    out.push_back(flatPixel(x0, base_y, kFrame));
    out.push_back(flatPixel(x1, base_y, kFrame));
    out.push_back(flatPixel(0.5f * (x0 + x1), tip_y, kFrame));
    const float inset = 1.5f * s;
    const float dir = tip_y < base_y ? -1.0f : 1.0f;
    out.push_back(flatPixel(x0 + inset, base_y, c));
    out.push_back(flatPixel(x1 - inset, base_y, c));
    out.push_back(flatPixel(0.5f * (x0 + x1), tip_y - dir * 2.0f * inset, c));
  };
  if (bar.above) triangle(y0 - s, y0 - s - tip, mapColor(bar.scale.map, 1.0));
  if (bar.below) triangle(y1 + s, y1 + s + tip, mapColor(bar.scale.map, 0.0));
  // Five ticks with values.
  for (int k = 0; k <= 4; ++k) {
    const double f = k / 4.0;
    const float y = y1 - static_cast<float>(f) * bar_h;
    pushRect(out, x1, y - 0.5f * s, x1 + 5.0f * s, y + 0.5f * s, kFrame);
    const std::string label =
        formatNumber(bar.label_scale * (bar.scale.lo + f * (bar.scale.hi - bar.scale.lo)));
    shadowText(out, x1 + 8.0f * s, y - 8.0f * s, label, s, o.text_color);
  }
}

void legend(const Overlay& o, int width, int s, std::vector<FlatVertex>& out) {
  float label_w = 0.0f;
  for (const LegendEntry& e : o.legend) label_w = std::max(label_w, textWidth(e.label, s));
  const float x0 = width - 12.0f * s - label_w - 22.0f * s;
  float y = 16.0f * s;
  for (const LegendEntry& e : o.legend) {
    Color c = e.color;
    c.a = 1.0f;
    pushRect(out, x0, y + 2.0f * s, x0 + 14.0f * s, y + 14.0f * s, c);
    pushFrame(out, x0, y + 2.0f * s, x0 + 14.0f * s, y + 14.0f * s, 1.0f, kFrame);
    shadowText(out, x0 + 22.0f * s, y, e.label, s, o.text_color);
    y += 20.0f * s;
  }
}

void timeStrip(const Overlay& o, int width, int height, int s, std::vector<FlatVertex>& out) {
  const TimeStrip& st = o.strip;
  const float w = std::round(0.34f * width);
  const float h = std::round(0.20f * height);
  const float x0 = 12.0f * s + 9.0f * 8 * s;
  const float y1 = height - 14.0f * s - 16.0f * s;
  const float x1 = x0 + w - 9.0f * 8 * s;
  const float y0 = y1 - h;
  pushRect(out, x0, y0, x1, y1, kPanel);
  pushFrame(out, x0, y0, x1, y1, 1.0f, kFrame);
  shadowText(out, x0, y0 - 18.0f * s, withUnit(st.label, st.unit), s, o.text_color);
  const std::size_t n = std::min(st.t.size(), st.value.size());
  if (n == 0) return;
  float t_lo = st.t[0], t_hi = st.t[0], v_lo = st.value[0], v_hi = st.value[0];
  for (std::size_t i = 0; i < n; ++i) {
    t_lo = std::min(t_lo, st.t[i]);
    t_hi = std::max(t_hi, st.t[i]);
    v_lo = std::min(v_lo, st.value[i]);
    v_hi = std::max(v_hi, st.value[i]);
  }
  t_hi = std::max(t_hi, st.t_now);
  if (t_hi <= t_lo) t_hi = t_lo + 1.0f;
  if (v_hi <= v_lo) {
    v_hi += 0.5f * std::max(std::abs(v_hi), 1.0f);
    v_lo -= 0.5f * std::max(std::abs(v_lo), 1.0f);
  }
  auto px = [&](float t) { return x0 + (t - t_lo) / (t_hi - t_lo) * (x1 - x0); };
  auto py = [&](float v) { return y1 - (v - v_lo) / (v_hi - v_lo) * (y1 - y0); };
  const Color line = {1.0f, 0.85f, 0.3f, 1.0f};
  const float lw = std::max(1.0f, 1.0f * s);
  // The curve as thin quads between successive samples (1 px lines vanish when scaled).
  for (std::size_t i = 1; i < n; ++i) {
    const float ax = px(st.t[i - 1]), ay = py(st.value[i - 1]);
    const float bx = px(st.t[i]), by = py(st.value[i]);
    const float dx = bx - ax, dy = by - ay;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (len <= 0.0f) continue;
    const float nx = -dy / len * lw * 0.75f, ny = dx / len * lw * 0.75f;
    const std::uint8_t r = toByte(line.r), g = toByte(line.g), b = toByte(line.b), a = 255;
    const FlatVertex q[4] = {{ax + nx, ay + ny, 0, r, g, b, a}, {ax - nx, ay - ny, 0, r, g, b, a},
                             {bx - nx, by - ny, 0, r, g, b, a}, {bx + nx, by + ny, 0, r, g, b, a}};
    out.insert(out.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  }
  const float xn = px(st.t_now);
  pushRect(out, xn - 0.5f * lw, y0, xn + 0.5f * lw, y1, {1.0f, 1.0f, 1.0f, 0.6f});
  shadowText(out, x0 - textWidth(formatNumber(v_hi), s) - 6.0f * s, y0 - 2.0f * s,
             formatNumber(v_hi), s, o.text_color);
  shadowText(out, x0 - textWidth(formatNumber(v_lo), s) - 6.0f * s, y1 - 14.0f * s,
             formatNumber(v_lo), s, o.text_color);
  const std::string t_label = formatNumber(t_hi) + " s";
  shadowText(out, x1 - textWidth(t_label, s), y1 + 3.0f * s, t_label, s, o.text_color);
  shadowText(out, x0, y1 + 3.0f * s, formatNumber(t_lo), s, o.text_color);
}

}  // namespace

void pushRect(std::vector<FlatVertex>& out, float x0, float y0, float x1, float y1,
              const Color& c) {
  const std::uint8_t r = toByte(c.r), g = toByte(c.g), b = toByte(c.b), a = toByte(c.a);
  const FlatVertex v00{x0, y0, 0, r, g, b, a}, v10{x1, y0, 0, r, g, b, a};
  const FlatVertex v11{x1, y1, 0, r, g, b, a}, v01{x0, y1, 0, r, g, b, a};
  out.insert(out.end(), {v00, v10, v11, v00, v11, v01});
}

float pushText(std::vector<FlatVertex>& out, float x, float y, const std::string& text,
               int scale, const Color& c) {
  const float s = static_cast<float>(scale);
  float cx = x;
  for (char ch : text) {
    const unsigned char* rows = glyphRows(ch);
    for (int row = 0; row < kFontHeight; ++row) {
      const unsigned bits = rows[row];
      // One quad per run of lit pixels in the row.
      int col = 0;
      while (col < kFontWidth) {
        if (!(bits & (0x80u >> col))) {
          ++col;
          continue;
        }
        const int start = col;
        while (col < kFontWidth && (bits & (0x80u >> col))) ++col;
        pushRect(out, cx + start * s, y + row * s, cx + col * s, y + (row + 1) * s, c);
      }
    }
    cx += kFontWidth * s;
  }
  return cx - x;
}

std::string formatNumber(double v) {
  char buf[32];
  const double a = std::abs(v);
  if (a == 0.0) return "0";
  if (a >= 1e-3 && a < 1e5) {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.2e", v);
  }
  return buf;
}

void buildOverlay(const Overlay& o, int width, int height, std::vector<FlatVertex>& out) {
  const int s = o.text_scale > 0 ? o.text_scale
                                 : std::max(1, static_cast<int>(std::lround(height / 720.0)));
  float y = 12.0f * s;
  if (!o.title.empty()) {
    shadowText(out, 12.0f * s, y, o.title, s, o.text_color);
    y += 20.0f * s;
  }
  if (o.show_time) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "t = %.4f s", o.time);
    shadowText(out, 12.0f * s, y, buf, s, o.text_color);
  }
  if (o.bar.visible) {
    colorBar(o, width, height, s, out);
  } else if (!o.legend.empty()) {
    legend(o, width, s, out);
  }
  if (o.strip.visible) timeStrip(o, width, height, s, out);
}

}  // namespace qs::render
