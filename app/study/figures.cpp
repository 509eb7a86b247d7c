#include "app/study/figures.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "app/io/atomic_file.h"

namespace qs::app {

namespace {

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string numbers(const std::vector<double>& v) {
  std::string o = "[";
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) std::snprintf(buf, sizeof buf, "%.6g", v[i]);
    else std::snprintf(buf, sizeof buf, "NaN");
    o += (i ? "," : "") + std::string(buf);
  }
  return o + "]";
}

// An axis range; an open end (NaN) is JSON's null, which matplotlib leaves to the data.
std::string pair(const std::array<double, 2>& a) {
  std::string o = "[";
  for (int k = 0; k < 2; ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", a[k]);
    o += (k ? "," : "") + (std::isfinite(a[k]) ? std::string(buf) : std::string("null"));
  }
  return o + "]";
}

std::string seriesJson(const Series& s) {
  std::string o = "{\"kind\":" + quoted(s.kind) + ",\"x\":" + numbers(s.x) + ",\"y\":" + numbers(s.y);
  if (!s.label.empty()) o += ",\"label\":" + quoted(s.label);
  if (!s.style.empty()) o += ",\"style\":" + quoted(s.style);
  if (!s.color.empty()) o += ",\"color\":" + quoted(s.color);
  if (!s.err.empty()) o += ",\"err\":" + numbers(s.err);
  if (!s.u.empty()) o += ",\"u\":" + numbers(s.u) + ",\"v\":" + numbers(s.v);
  char buf[96];
  std::snprintf(buf, sizeof buf, ",\"size\":%g,\"width\":%g,\"alpha\":%g}", s.size, s.width, s.alpha);
  return o + buf;
}

}  // namespace

void drawFigures(const std::vector<Figure>& figures, const std::string& manifest,
                 const std::string& script) {
  std::string j = "{\"figures\":[";
  for (std::size_t f = 0; f < figures.size(); ++f) {
    const Figure& fig = figures[f];
    j += (f ? ",\n" : "\n") + std::string("{\"file\":") + quoted(fig.file);
    if (!fig.title.empty()) j += ",\"title\":" + quoted(fig.title);
    if (fig.columns > 0) j += ",\"columns\":" + std::to_string(fig.columns);
    if (fig.width > 0.0) j += ",\"size\":" + numbers({fig.width, fig.height});
    j += ",\"panels\":[";
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
      const Panel& pn = fig.panels[p];
      j += (p ? "," : "") + std::string("{\"title\":") + quoted(pn.title) + ",\"xlabel\":" +
           quoted(pn.xlabel) + ",\"ylabel\":" + quoted(pn.ylabel);
      if (!pn.xscale.empty()) j += ",\"xscale\":" + quoted(pn.xscale);
      if (std::isfinite(pn.xlim[0])) j += ",\"xlim\":" + pair(pn.xlim);
      if (std::isfinite(pn.ylim[0])) j += ",\"ylim\":" + pair(pn.ylim);
      j += ",\"series\":[";
      for (std::size_t s = 0; s < pn.series.size(); ++s) j += (s ? "," : "") + seriesJson(pn.series[s]);
      j += "]}";
    }
    j += "]}";
  }
  j += "\n]}\n";
  writeFileAtomically(manifest, j);
  // Debian's own interpreter where there is one: python3-matplotlib is installed for it, and
  // a python3 earlier on the PATH (a pyenv or a virtual environment) may lack it.
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + script + "' '" + manifest + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    throw std::runtime_error(
        "drawing the figures failed (" + cmd +
        "): the plots need python3 with matplotlib (Debian: apt-get install python3-matplotlib; "
        "scripts/deps installs it)");
  }
}

}  // namespace qs::app
