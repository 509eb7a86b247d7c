// Scenario files: the key table, the TOML reader, `--set` overrides and the resolved writer.
// One table (kKeys) lists every key with its type, range and field; parsing, overriding and
// writing all walk it, so a key cannot be documented but unread, or read but not written back.
#include "app/io/scenario_file.h"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <algorithm>
#include <limits>
#include <sstream>

#include "app/sim/error.h"

#ifndef QS_ASSETS_DIR
#define QS_ASSETS_DIR "assets"
#endif

namespace qs::app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Kind {
  kString, kDouble, kInt, kInt64, kBool, kAutoBool, kInt3, kDouble3, kCell, kCells, kProcedure,
  kFaces, kSources
};

struct Key {
  const char* name;   // "section.key"
  Kind kind;
  double lo, hi;      // inclusive range for numbers (per component for arrays)
  bool lo_open;       // true: value must be > lo
  std::function<void*(Scenario&)> field;
};

#define QS_FIELD(f) [](Scenario& s) -> void* { return &s.f; }

const std::vector<Key>& keys() {
  static const std::vector<Key> k = {
      {"scenario.name", Kind::kString, 0, 0, false, QS_FIELD(name)},
      {"scenario.description", Kind::kString, 0, 0, false, QS_FIELD(description)},
      {"scenario.procedure", Kind::kProcedure, 0, 0, false, QS_FIELD(procedure)},

      {"specimen.lattice", Kind::kInt3, 1, 200, false, QS_FIELD(lattice)},
      {"specimen.spacing", Kind::kDouble, 0, 1, true, QS_FIELD(spacing)},
      {"specimen.radius_mean", Kind::kDouble, 0, 1, true, QS_FIELD(radius_mean)},
      {"specimen.radius_sd", Kind::kDouble, 0, 1, false, QS_FIELD(radius_sd)},
      {"specimen.radius_min", Kind::kDouble, 0, 1, false, QS_FIELD(radius_min)},
      {"specimen.radius_max", Kind::kDouble, 0, 1, true, QS_FIELD(radius_max)},
      {"specimen.grain_density", Kind::kDouble, 0, 1e5, true, QS_FIELD(grain_density)},
      {"specimen.seed", Kind::kInt64, 0, 9.0e18, false, QS_FIELD(seed)},
      {"specimen.cache_dir", Kind::kString, 0, 0, false, QS_FIELD(cache_dir)},

      {"contact.youngs_modulus", Kind::kDouble, 0, 1e12, true, QS_FIELD(youngs_modulus)},
      {"contact.poisson_ratio", Kind::kDouble, 0, 0.49, false, QS_FIELD(poisson_ratio)},
      {"contact.damping", Kind::kDouble, 0, 0.99, false, QS_FIELD(damping)},
      {"contact.friction", Kind::kDouble, 0, 10, false, QS_FIELD(friction)},
      {"contact.wall_friction", Kind::kDouble, 0, 10, false, QS_FIELD(wall_friction)},

      {"time.dt", Kind::kDouble, 0, 1, true, QS_FIELD(dt)},
      {"time.end_time", Kind::kDouble, 0, 1e6, true, QS_FIELD(end_time)},
      {"time.output_interval", Kind::kDouble, 0, 1e6, true, QS_FIELD(output_interval)},
      {"time.checkpoint_steps", Kind::kInt64, 1, 1e15, false, QS_FIELD(checkpoint_steps)},
      {"time.vtk_interval", Kind::kDouble, 0, 1e6, true, QS_FIELD(vtk_interval)},
      {"time.threads", Kind::kInt, 0, 1024, false, QS_FIELD(threads)},

      {"water.cells", Kind::kInt3, 0, 200, false, QS_FIELD(cells)},
      {"water.bulk_modulus", Kind::kDouble, 0, 1e12, true, QS_FIELD(bulk_modulus)},
      {"water.density", Kind::kDouble, 0, 1e5, true, QS_FIELD(water_density)},
      {"water.permeability", Kind::kDouble3, 0, 1e3, true, QS_FIELD(permeability)},
      {"water.kozeny_carman", Kind::kAutoBool, 0, 0, false, QS_FIELD(kozeny_carman)},
      {"water.implicit", Kind::kBool, 0, 0, false, QS_FIELD(implicit)},
      {"water.grain_advection", Kind::kAutoBool, 0, 0, false, QS_FIELD(grain_advection)},
      {"water.solver_tolerance", Kind::kDouble, 0, 1e9, true, QS_FIELD(solver_tolerance)},
      {"water.solver_max_iterations", Kind::kInt, 1, 1e6, false, QS_FIELD(solver_max_iterations)},
      {"water.sources", Kind::kSources, -1e3, 1e3, false, QS_FIELD(sources)},

      {"packing.water", Kind::kBool, 0, 0, false, QS_FIELD(packing_water)},
      {"packing.friction", Kind::kDouble, 0, 10, false, QS_FIELD(packing_friction)},
      {"packing.bulk_modulus", Kind::kDouble, 0, 1e12, true, QS_FIELD(packing_bulk_modulus)},
      {"packing.permeability", Kind::kDouble, 0, 1e3, true, QS_FIELD(packing_permeability)},
      {"packing.ke_threshold", Kind::kDouble, 0, 1e6, false, QS_FIELD(packing_ke_threshold)},
      {"packing.u_threshold", Kind::kDouble, 0, 1e9, false, QS_FIELD(packing_u_threshold)},
      {"packing.min_time", Kind::kDouble, 0, 1e6, false, QS_FIELD(packing_min_time)},
      {"packing.max_time", Kind::kDouble, 0, 1e6, true, QS_FIELD(packing_max_time)},

      {"cyclic.confining_pressure", Kind::kDouble, 0, 1e9, false, QS_FIELD(confining_pressure)},
      {"cyclic.vertical_stress", Kind::kDouble, 0, 1e9, false, QS_FIELD(vertical_stress)},
      {"cyclic.amplitude", Kind::kDouble, 0, 1, false, QS_FIELD(amplitude)},
      {"cyclic.period", Kind::kDouble, 0, 1e6, true, QS_FIELD(period)},
      {"cyclic.cycles", Kind::kInt, 0, 1e6, false, QS_FIELD(cycles)},
      {"cyclic.side_thickness", Kind::kDouble, 0, 1, false, QS_FIELD(side_thickness)},
      {"cyclic.plate_thickness", Kind::kDouble, 0, 1, true, QS_FIELD(plate_thickness)},
      {"cyclic.consolidation_time", Kind::kDouble, 0, 1e6, false, QS_FIELD(consolidation_time)},
      {"cyclic.liquefied_r_u", Kind::kDouble, 0, 10, true, QS_FIELD(liquefied_r_u)},

      {"seepage.rest_time", Kind::kDouble, 0, 1e6, false, QS_FIELD(seepage_rest_time)},
      {"seepage.ramp_time", Kind::kDouble, 0, 1e6, true, QS_FIELD(seepage_ramp_time)},
      {"seepage.final_gradient", Kind::kDouble, 0, 100, false, QS_FIELD(seepage_final_gradient)},

      {"consolidation.seating_stress", Kind::kDouble, 0, 1e9, false, QS_FIELD(seating_stress)},
      {"consolidation.load_stress", Kind::kDouble, 0, 1e9, false, QS_FIELD(load_stress)},
      {"consolidation.load_time", Kind::kDouble, 0, 1e6, false, QS_FIELD(load_time)},
      {"consolidation.plate_thickness", Kind::kDouble, 0, 1, true,
       QS_FIELD(oedometer_plate_thickness)},

      {"boiling.injection_cell", Kind::kCell, 1, 200, false, QS_FIELD(injection)},
      {"boiling.injection_rate", Kind::kDouble, 0, 1e3, false, QS_FIELD(injection_rate)},
      {"boiling.injection_start", Kind::kDouble, 0, 1e6, false, QS_FIELD(injection_start)},
      {"boiling.injection_end", Kind::kDouble, 0, 1e6, false, QS_FIELD(injection_end)},
      {"boiling.kz_factor", Kind::kDouble, 0, 1e6, true, QS_FIELD(kz_factor)},
      {"boiling.strip", Kind::kCells, 1, 200, false, QS_FIELD(strip)},

      {"output.probes", Kind::kCells, 1, 200, false, QS_FIELD(probes)},

      // A face's pressure history is bounded like the stresses, its inflow history like the
      // injection rate (the range is that of the values; times are >= 0 and ascending).
      {"faces.consolidation", Kind::kFaces, -1e9, 1e9, false, QS_FIELD(faces_consolidation)},
      {"faces.test", Kind::kFaces, -1e9, 1e9, false, QS_FIELD(faces_test)},
  };
  return k;
}
#undef QS_FIELD

const Key* findKey(const std::string& name) {
  for (const Key& k : keys()) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

// Levenshtein distance between a and b (single-character inserts, deletes and substitutions).
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// What an unknown key is told: the nearest known key when it is a slip of a few characters
// (at most a quarter of its length), else where the keys are listed.
std::string unknownKeyHint(const std::string& name) {
  const Key* best = nullptr;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const Key& k : keys()) {
    const std::size_t d = editDistance(name, k.name);
    if (d < best_d) best = &k, best_d = d;
  }
  if (best && best_d <= std::max<std::size_t>(1, name.size() / 4)) {
    return "did you mean '" + std::string(best->name) + "'? (the keys: docs/scenario.md)";
  }
  return "expected one of the keys in docs/scenario.md";
}

const char* procedureName(Procedure p) {
  switch (p) {
    case Procedure::kPacking: return "packing";
    case Procedure::kCyclicTorsion: return "cyclic-torsion";
    case Procedure::kSandBoiling: return "sand-boiling";
    case Procedure::kSeepage: return "seepage";
    case Procedure::kConsolidation: return "consolidation";
  }
  return "packing";
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

// Short form of a number for messages (the resolved file keeps all 17 digits).
std::string brief(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string nodeText(const toml::node& n) {
  std::ostringstream o;
  if (auto f = n.as_floating_point()) {
    o << brief(f->get());
    return o.str();
  }
  if (auto s = n.as_string()) {
    o << '"' << s->get() << '"';
    return o.str();
  }
  n.visit([&o](auto&& v) { o << v; });
  // On one line (toml++ spreads some arrays over several).
  std::string text;
  for (char c : o.str()) {
    if (c == '\n' || c == ' ') {
      if (!text.empty() && text.back() != ' ') text += ' ';
    } else {
      text += c;
    }
  }
  return text;
}

[[noreturn]] void fail(const std::string& source, const std::string& key, const toml::node& n,
                       const std::string& expected) {
  throw InputError(source + ": key '" + key + "' = " + nodeText(n) + ": expected " + expected);
}

std::string rangeText(const Key& k) {
  std::string lo = k.lo_open ? "> " + brief(k.lo) : ">= " + brief(k.lo);
  return lo + " and <= " + brief(k.hi);
}

double number(const toml::node& n, const Key& k, const std::string& src, bool integer) {
  double v;
  if (auto i = n.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (auto f = n.as_floating_point(); f && !integer) {
    v = f->get();
  } else {
    fail(src, k.name, n, integer ? "an integer" : "a number");
  }
  const bool ok = std::isfinite(v) && (k.lo_open ? v > k.lo : v >= k.lo) && v <= k.hi;
  if (!ok) fail(src, k.name, n, std::string(integer ? "an integer " : "a number ") + rangeText(k));
  return v;
}

Cell cellOf(const toml::node& n, const Key& k, const std::string& src) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) fail(src, k.name, n, "a cell [j, k, l] of three integers (1-based)");
  int c[3];
  for (int i = 0; i < 3; ++i) c[i] = static_cast<int>(number(*a->get(i), k, src, true));
  return Cell{c[0], c[1], c[2]};
}

// Largest |rate| of an inflow history or a source, m^3/s (as boiling.injection_rate).
constexpr double kMaxRate = 1e3;

// A history [[t, v], ...]: at least one point, each two finite numbers, t >= 0 and ascending
// (equal times make a step), |v| <= bound.
History2 historyOf(const toml::node& n, const std::string& key, const std::string& src,
                   double bound, const char* unit) {
  const toml::array* a = n.as_array();
  const std::string what = std::string("a history [[t, value], ...] of one or more points, t in s ")
                           + ">= 0 and ascending, |value| <= " + brief(bound) + " " + unit;
  if (!a || a->empty()) fail(src, key, n, what);
  History2 h;
  for (const toml::node& p : *a) {
    const toml::array* pt = p.as_array();
    if (!pt || pt->size() != 2) fail(src, key, n, what);
    std::array<double, 2> v{};
    for (int i = 0; i < 2; ++i) {
      const toml::node& x = *pt->get(i);
      if (auto f = x.as_floating_point()) v[i] = f->get();
      else if (auto k = x.as_integer()) v[i] = static_cast<double>(k->get());
      else fail(src, key, n, what);
      if (!std::isfinite(v[i])) fail(src, key, n, what);
    }
    if (v[0] < 0.0 || v[0] > 1e6 || std::fabs(v[1]) > bound || (!h.empty() && v[0] < h.back()[0])) {
      fail(src, key, n, what);
    }
    h.push_back(v);
  }
  return h;
}

// One face's condition: "closed", "drained", "seepage", { drained = u }, { pressure = [[t, u],
// ...] } or { inflow = [[t, q], ...] }.
FaceSpec faceOf(const toml::node& n, const std::string& key, const std::string& src, double bound) {
  const std::string what =
      "\"closed\", \"drained\", \"seepage\", { drained = u }, { pressure = [[t, u], ...] } or "
      "{ inflow = [[t, q], ...] } (u in Pa, q in m^3/s into the specimen)";
  FaceSpec f;
  f.given = true;
  if (auto v = n.as_string()) {
    if (v->get() == "closed") return f;
    if (v->get() == "drained") {
      f.kind = FaceSpec::Kind::kDrained;
      return f;
    }
    if (v->get() == "seepage") {
      f.kind = FaceSpec::Kind::kSeepageRamp;
      return f;
    }
    fail(src, key, n, what);
  }
  const toml::table* t = n.as_table();
  if (!t || t->size() != 1) fail(src, key, n, what);
  const auto entry = t->begin();  // kept: its pair refers into the iterator
  const toml::key& name = entry->first;
  const toml::node& value = entry->second;
  const std::string sub = key + "." + std::string(name.str());
  if (name == "drained") {
    f.kind = FaceSpec::Kind::kDrained;
    const auto* x = value.as_floating_point();
    const auto* i = value.as_integer();
    f.pressure = x ? x->get() : i ? static_cast<double>(i->get()) : NAN;
    if (!std::isfinite(f.pressure) || std::fabs(f.pressure) > bound) {
      fail(src, sub, value, "a pressure in Pa, |u| <= " + brief(bound));
    }
  } else if (name == "pressure") {
    f.kind = FaceSpec::Kind::kPressure;
    f.history = historyOf(value, sub, src, bound, "Pa");
  } else if (name == "inflow") {
    f.kind = FaceSpec::Kind::kInflow;
    f.history = historyOf(value, sub, src, kMaxRate, "m^3/s");
  } else {
    fail(src, key, n, what);
  }
  return f;
}

void assign(Scenario& s, const Key& k, const toml::node& n, const std::string& src) {
  void* f = k.field(s);
  switch (k.kind) {
    case Kind::kString: {
      auto v = n.as_string();
      if (!v) fail(src, k.name, n, "a string");
      *static_cast<std::string*>(f) = v->get();
      break;
    }
    case Kind::kProcedure: {
      auto v = n.as_string();
      const std::string p = v ? v->get() : "";
      if (p == "packing") *static_cast<Procedure*>(f) = Procedure::kPacking;
      else if (p == "cyclic-torsion") *static_cast<Procedure*>(f) = Procedure::kCyclicTorsion;
      else if (p == "sand-boiling") *static_cast<Procedure*>(f) = Procedure::kSandBoiling;
      else if (p == "seepage") *static_cast<Procedure*>(f) = Procedure::kSeepage;
      else if (p == "consolidation") *static_cast<Procedure*>(f) = Procedure::kConsolidation;
      else fail(src, k.name, n, "one of \"packing\", \"cyclic-torsion\", \"sand-boiling\", \"seepage\", \"consolidation\"");
      break;
    }
    case Kind::kBool: {
      auto v = n.as_boolean();
      if (!v) fail(src, k.name, n, "true or false");
      *static_cast<bool*>(f) = v->get();
      break;
    }
    case Kind::kAutoBool: {
      auto v = n.as_boolean();
      if (!v) fail(src, k.name, n, "true or false");
      *static_cast<int*>(f) = v->get() ? 1 : 0;
      break;
    }
    case Kind::kDouble: *static_cast<double*>(f) = number(n, k, src, false); break;
    case Kind::kInt: *static_cast<int*>(f) = static_cast<int>(number(n, k, src, true)); break;
    case Kind::kInt64: {
      auto v = n.as_integer();
      if (!v || v->get() < static_cast<std::int64_t>(k.lo)) {
        fail(src, k.name, n, "an integer " + rangeText(k));
      }
      if (k.field(s) == &s.seed) {
        s.seed = static_cast<std::uint64_t>(v->get());
      } else {
        *static_cast<std::int64_t*>(f) = v->get();
      }
      break;
    }
    case Kind::kInt3:
    case Kind::kDouble3: {
      const toml::array* a = n.as_array();
      const bool integer = k.kind == Kind::kInt3;
      if (!a || a->size() != 3) {
        fail(src, k.name, n, integer ? "three integers [x, y, z]" : "three numbers [x, y, z]");
      }
      for (int i = 0; i < 3; ++i) {
        const double v = number(*a->get(i), k, src, integer);
        if (integer) (*static_cast<std::array<int, 3>*>(f))[i] = static_cast<int>(v);
        else (*static_cast<std::array<double, 3>*>(f))[i] = v;
      }
      break;
    }
    case Kind::kCell: *static_cast<Cell*>(f) = cellOf(n, k, src); break;
    case Kind::kFaces: {
      // Only the faces named change (a --set of one face keeps the others).
      const toml::table* t = n.as_table();
      if (!t) {
        fail(src, k.name, n,
             "a table of faces { top = ..., base = ..., side_low = ..., side_high = ... }");
      }
      FaceSet& faces = *static_cast<FaceSet*>(f);
      for (const auto& [face, value] : *t) {
        const std::string key = std::string(k.name) + "." + std::string(face.str());
        int which = -1;
        for (int i = 0; i < 4; ++i) {
          if (face == kFaceNames[i]) which = i;
        }
        if (face == "x_low" || face == "x_high") {
          fail(src, key, value, "no condition: x is periodic (water and grains cross it)");
        }
        if (which < 0) fail(src, key, value, "a face: top, base, side_low or side_high");
        faces[which] = faceOf(value, key, src, k.hi);
      }
      break;
    }
    case Kind::kSources: {
      const std::string what =
          "a list of sources [{ cell = [j, k, l], rate = [[t, q], ...] }, ...]";
      const toml::array* a = n.as_array();
      if (!a) fail(src, k.name, n, what);
      std::vector<SourceSpec> sources;
      for (const toml::node& e : *a) {
        const toml::table* t = e.as_table();
        if (!t || t->size() != 2 || !t->get("cell") || !t->get("rate")) fail(src, k.name, e, what);
        SourceSpec sp;
        const Key cell_key{k.name, Kind::kCell, 1, 200, false, nullptr};
        sp.cell = cellOf(*t->get("cell"), cell_key, src);
        sp.rate = historyOf(*t->get("rate"), std::string(k.name) + ".rate", src, kMaxRate, "m^3/s");
        sources.push_back(sp);
      }
      *static_cast<std::vector<SourceSpec>*>(f) = sources;
      break;
    }
    case Kind::kCells: {
      const toml::array* a = n.as_array();
      if (!a) fail(src, k.name, n, "a list of cells [[j, k, l], ...]");
      std::vector<Cell> cells;
      for (const toml::node& c : *a) cells.push_back(cellOf(c, k, src));
      *static_cast<std::vector<Cell>*>(f) = cells;
      break;
    }
  }
}

std::string historyText(const History2& h) {
  std::string o = "[";
  for (std::size_t i = 0; i < h.size(); ++i) {
    o += (i ? ", [" : "[") + fmt(h[i][0]) + ", " + fmt(h[i][1]) + "]";
  }
  return o + "]";
}

std::string faceText(const FaceSpec& f) {
  switch (f.kind) {
    case FaceSpec::Kind::kClosed: return "\"closed\"";
    case FaceSpec::Kind::kDrained:
      return f.pressure == 0.0 ? "\"drained\"" : "{ drained = " + fmt(f.pressure) + " }";
    case FaceSpec::Kind::kPressure: return "{ pressure = " + historyText(f.history) + " }";
    case FaceSpec::Kind::kInflow: return "{ inflow = " + historyText(f.history) + " }";
    case FaceSpec::Kind::kSeepageRamp: return "\"seepage\"";
  }
  return "\"closed\"";
}

std::string cellText(const Cell& c) {
  return "[" + std::to_string(c.j) + ", " + std::to_string(c.k) + ", " + std::to_string(c.l) + "]";
}

std::string valueText(Scenario& s, const Key& k) {
  void* f = k.field(s);
  const auto cell = cellText;
  switch (k.kind) {
    case Kind::kString: {
      std::ostringstream o;
      o << toml::value<std::string>(*static_cast<std::string*>(f));
      return o.str();
    }
    case Kind::kProcedure:
      return std::string("\"") + procedureName(*static_cast<Procedure*>(f)) + "\"";
    case Kind::kBool: return *static_cast<bool*>(f) ? "true" : "false";
    case Kind::kAutoBool: return *static_cast<int*>(f) > 0 ? "true" : "false";
    case Kind::kDouble: return fmt(*static_cast<double*>(f));
    case Kind::kInt: return std::to_string(*static_cast<int*>(f));
    case Kind::kInt64:
      if (f == &s.seed) return std::to_string(s.seed);
      return std::to_string(*static_cast<std::int64_t*>(f));
    case Kind::kInt3: {
      const auto& a = *static_cast<std::array<int, 3>*>(f);
      return "[" + std::to_string(a[0]) + ", " + std::to_string(a[1]) + ", " + std::to_string(a[2]) + "]";
    }
    case Kind::kDouble3: {
      const auto& a = *static_cast<std::array<double, 3>*>(f);
      return "[" + fmt(a[0]) + ", " + fmt(a[1]) + ", " + fmt(a[2]) + "]";
    }
    case Kind::kCell: return cell(*static_cast<Cell*>(f));
    case Kind::kFaces: {
      std::string o = "{ ";
      const FaceSet& faces = *static_cast<FaceSet*>(f);
      for (int i = 0; i < 4; ++i) {
        o += (i ? ", " : "") + std::string(kFaceNames[i]) + " = " + faceText(faces[i]);
      }
      return o + " }";
    }
    case Kind::kSources: {
      std::string o = "[";
      const auto& v = *static_cast<std::vector<SourceSpec>*>(f);
      for (std::size_t i = 0; i < v.size(); ++i) {
        o += (i ? ", " : "") + std::string("{ cell = ") + cell(v[i].cell) + ", rate = " +
             historyText(v[i].rate) + " }";
      }
      return o + "]";
    }
    case Kind::kCells: {
      std::string o = "[";
      const auto& v = *static_cast<std::vector<Cell>*>(f);
      for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + cell(v[i]);
      return o + "]";
    }
  }
  return "";
}

void applyTable(Scenario& s, const toml::table& root, const std::string& src) {
  for (const auto& [section, node] : root) {
    const toml::table* t = node.as_table();
    if (!t) {
      throw InputError(src + ": key '" + std::string(section.str()) + "' = " + nodeText(node) +
                       ": expected a section [" + std::string(section.str()) + "]");
    }
    for (const auto& [key, value] : *t) {
      const std::string name = std::string(section.str()) + "." + std::string(key.str());
      const Key* k = findKey(name);
      if (!k) {
        throw InputError(src + ": unknown key '" + name + "' = " + nodeText(value) + ": " +
                         unknownKeyHint(name));
      }
      assign(s, *k, value, src);
    }
  }
}

toml::table parseText(const std::string& text, const std::string& src) {
  try {
    return toml::parse(std::string_view(text), std::string_view(src));
  } catch (const toml::parse_error& e) {
    // The key of the line the parser stopped on, with its section, when the line has one.
    const auto line_no = static_cast<std::size_t>(e.source().begin.line);
    std::istringstream lines(text);
    std::string line, section, key;
    for (std::size_t n = 1; std::getline(lines, line) && n <= line_no; ++n) {
      const std::size_t start = line.find_first_not_of(" \t");
      if (start == std::string::npos) continue;
      if (line[start] == '[' && n < line_no) {
        const std::size_t close = line.find(']', start);
        if (close != std::string::npos) section = line.substr(start + 1, close - start - 1);
      } else if (n == line_no) {
        const std::size_t eq = line.find('=', start);
        if (eq != std::string::npos) {
          std::string k = line.substr(start, eq - start);
          while (!k.empty() && (k.back() == ' ' || k.back() == '\t')) k.pop_back();
          key = section.empty() ? k : section + "." + k;
        }
      }
    }
    std::ostringstream o;
    o << src << ":" << line_no << (key.empty() ? "" : ": key '" + key + "'") << ": not valid TOML: " << e.description();
    throw InputError(o.str());
  }
}

void applySet(Scenario& s, const std::string& set) {
  const std::string src = "--set " + set;
  const auto eq = set.find('=');
  if (eq == std::string::npos) throw InputError(src + ": expected key=value");
  const std::string key = set.substr(0, eq);
  const std::string value = set.substr(eq + 1);
  // A key, or one face of a face table (faces.test.top): the table is the part before the last dot.
  const auto dot = key.rfind('.');
  const Key* table = dot == std::string::npos ? nullptr : findKey(key.substr(0, dot));
  const bool face = table && table->kind == Kind::kFaces;
  if (dot == std::string::npos || (!findKey(key) && !face) || key.find('.') == 0) {
    throw InputError(src + ": unknown key '" + key + "' = " + value + ": " + unknownKeyHint(key));
  }
  const std::string head = "[" + key.substr(0, dot) + "]\n" + key.substr(dot + 1) + " = ";
  toml::table t;
  try {
    t = toml::parse(std::string_view(head + value + "\n"), std::string_view("--set"));
  } catch (const toml::parse_error&) {
    // A bare word is taken as a string (e.g. --set scenario.procedure=packing).
    std::ostringstream q;
    q << toml::value<std::string>(value);
    t = parseText(head + q.str() + "\n", src);
  }
  applyTable(s, t, src);
}

// What a scenario leaves to its procedure. The faces: the consolidation (or rest) drains
// through the top; the test is undrained in cyclic torsion and drains through the top
// otherwise, the seepage's base ramping its pressure. Kozeny-Carman permeability where cells
// can empty (docs/pore_water.md says why). The x and y cells about kCellRadii mean radii wide.
void resolveDefaults(Scenario& s) {
  if (s.kozeny_carman < 0) s.kozeny_carman = freeSurface(s.procedure) ? 1 : 0;
  // The carried water where it is validated, the oedometer; elsewhere the seed's flux stays
  // (docs/pore_water.md): cyclic torsion's membrane lets grains out of a liquefied specimen that
  // flows with its water, and the seepage's bed, lifting off the base, takes water in through
  // the base's pressure face at its cells' velocity although the grains at the wall are still.
  if (s.grain_advection < 0) s.grain_advection = s.procedure == Procedure::kConsolidation ? 1 : 0;
  for (int a = 0; a < 2; ++a) {
    const double length = 2.0 * s.lattice[a] * s.spacing;
    if (s.cells[a] == 0) s.cells[a] = defaultCellCount(length, s.radius_mean);
  }
  constexpr int kBase = 2, kTop = 3;
  for (int i = 0; i < 4; ++i) {
    FaceSpec drained;
    drained.kind = FaceSpec::Kind::kDrained;
    FaceSpec& c = s.faces_consolidation[i];
    FaceSpec& t = s.faces_test[i];
    if (!c.given) c = i == kTop ? drained : FaceSpec{};
    // Sand boiling, seepage and the oedometer drain through the top in the test too.
    const bool top_drained = s.procedure != Procedure::kCyclicTorsion;
    if (!t.given) {
      t = i == kTop && top_drained ? drained : FaceSpec{};
      if (i == kBase && s.procedure == Procedure::kSeepage) t.kind = FaceSpec::Kind::kSeepageRamp;
    }
    c.given = t.given = true;
  }
}

void validate(const Scenario& s, const std::string& src) {
  auto bad = [&](const std::string& key, const std::string& value, const std::string& what) {
    throw InputError(src + ": key '" + key + "' = " + value + ": expected " + what);
  };
  if (s.radius_min >= s.radius_max) {
    bad("specimen.radius_min", fmt(s.radius_min), "less than specimen.radius_max = " + fmt(s.radius_max));
  }
  if (s.radius_mean <= s.radius_min || s.radius_mean >= s.radius_max) {
    bad("specimen.radius_mean", fmt(s.radius_mean), "between radius_min and radius_max");
  }
  if (s.spacing < 2.0 * s.radius_max) {
    bad("specimen.spacing", fmt(s.spacing),
        "at least 2 * specimen.radius_max = " + fmt(2.0 * s.radius_max) + " (placed elements must not overlap)");
  }
  // Cells at least one grain diameter wide (the pore-volume stage shares a sphere among at most
  // two cells per axis). L_x and L_y are known now; the specimen's height is not until it has
  // packed, but it is at most that of a packing of solid fraction 0.5 (looser than any random
  // packing of spheres, about 0.55), so z cells too fine even for that height are refused now,
  // before minutes of packing, and the rest when the test begins (checkCellsInGrid).
  if (s.procedure != Procedure::kPacking) {  // the packing's grid is its own (packingGrid)
    const double d = 2.0 * s.radius_max;
    const double lx = 2.0 * s.lattice[0] * s.spacing, ly = 2.0 * s.lattice[1] * s.spacing;
    const double solid = estimatedSolidVolume(s);
    const double h_max = std::min(2.0 * s.lattice[2] * s.spacing, solid / (0.5 * lx * ly)) + 0.5 * s.radius_mean;
    const double widths[3] = {lx, ly, h_max};
    for (int a = 0; a < 3; ++a) {
      if (s.cells[a] > 0 && widths[a] / s.cells[a] < d) {
        char what[240];
        std::snprintf(what, sizeof what,
                      "cells at least one grain diameter (2 * radius_max = %.4g m) wide: %d cells over %s %.4g m "
                      "are %.4g m wide (at most %d)",
                      d, s.cells[a], a < 2 ? (a == 0 ? "L_x =" : "L_y =") : "the packed height, at most",
                      widths[a], widths[a] / s.cells[a], std::max(1, static_cast<int>(widths[a] / d)));
        bad("water.cells", "[" + std::to_string(s.cells[0]) + ", " + std::to_string(s.cells[1]) + ", " +
                               std::to_string(s.cells[2]) + "]",
            what);
      }
    }
  }
  // z cells of 0 follow from the specimen's top when the test begins (beginTest checks the
  // cells against them there).
  std::string key;
  Cell c;
  const int nz = s.cells[2] > 0 ? s.cells[2] : std::numeric_limits<int>::max();
  if (cellOutside(s, {s.cells[0], s.cells[1], nz}, key, c)) {
    bad(key, cellText(c),
        "a cell inside water.cells = [" + std::to_string(s.cells[0]) + ", " +
            std::to_string(s.cells[1]) + ", " + std::to_string(s.cells[2]) + "]");
  }
  // The seepage ramp is the seepage test's base, nowhere else.
  for (int i = 0; i < 4; ++i) {
    const char* what = "the seepage ramp only at faces.test.base with procedure = \"seepage\"";
    if (s.faces_consolidation[i].kind == FaceSpec::Kind::kSeepageRamp) {
      bad(std::string("faces.consolidation.") + kFaceNames[i], "\"seepage\"", what);
    }
    const bool ramp_ok = i == 2 && s.procedure == Procedure::kSeepage;
    if (s.faces_test[i].kind == FaceSpec::Kind::kSeepageRamp && !ramp_ok) {
      bad(std::string("faces.test.") + kFaceNames[i], "\"seepage\"", what);
    }
  }
  if (s.injection_end < s.injection_start) {
    bad("boiling.injection_end", fmt(s.injection_end), "not before boiling.injection_start");
  }
  // A step so small that the run could never end is a slip, not a request (1e12 steps would take
  // years at this program's rate).
  for (const auto& [key, t] : {std::pair<const char*, double>{"time.end_time", s.end_time},
                               {"packing.max_time", s.packing_max_time}}) {
    if (t / s.dt > 1e12) {
      bad("time.dt", fmt(s.dt),
          std::string("at least ") + key + " / 1e12 = " + fmt(t / 1e12) + " s (" + fmt(t / s.dt) +
              " steps could never be run)");
    }
  }
  if (s.packing_min_time > s.packing_max_time) {
    bad("packing.min_time", fmt(s.packing_min_time), "not after packing.max_time");
  }
}

std::string assetsDir() {
  if (const char* env = std::getenv("QS_ASSETS_DIR")) return env;
  return QS_ASSETS_DIR;
}

}  // namespace

std::string assetPath(const std::string& relative) { return assetsDir() + "/" + relative; }

std::vector<std::string> builtinScenarios() {
  return {"packing",      "cyclic-torsion",  "cyclic-torsion-drained", "sand-boiling",
          "quick-condition", "consolidation", "demo"};
}

std::string builtinScenarioPath(const std::string& name) {
  for (const std::string& b : builtinScenarios()) {
    if (b == name) return assetsDir() + "/scenarios/" + name + ".toml";
  }
  return "";
}

std::string builtinDescription(const std::string& name) {
  const std::string path = builtinScenarioPath(name);
  if (path.empty()) return "";
  try {
    return readScenario(path, {}).description;
  } catch (const InputError& e) {
    return std::string("(unreadable: ") + e.what() + ")";
  }
}

Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::vector<std::string>& sets) {
  Scenario s;
  applyTable(s, parseText(text, source), source);
  for (const std::string& set : sets) applySet(s, set);
  resolveDefaults(s);
  validate(s, source);
  s.source = source;
  return s;
}

Scenario readScenario(const std::string& name_or_path, const std::vector<std::string>& sets) {
  std::string path = builtinScenarioPath(name_or_path);
  if (path.empty()) path = name_or_path;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": is a folder: expected a built-in name or a scenario .toml file");
  }
  std::ifstream in(path);
  if (!in) {
    std::string names;
    for (const std::string& b : builtinScenarios()) names += (names.empty() ? "" : ", ") + b;
    throw InputError(path + ": scenario file not found: expected a built-in name (" + names +
                     ") or a readable .toml file");
  }
  std::stringstream buf;
  buf << in.rdbuf();
  Scenario s = parseScenario(buf.str(), path, sets);
  if (s.name == Scenario{}.name) s.name = std::filesystem::path(path).stem().string();
  return s;
}

std::string resolvedToml(const Scenario& s_in) {
  Scenario s = s_in;
  std::string out = "# Resolved scenario: every key with the value this run used (docs/scenario.md).\n";
  std::string section;
  for (const Key& k : keys()) {
    const std::string name = k.name;
    const auto dot = name.find('.');
    const std::string sec = name.substr(0, dot);
    if (sec != section) {
      out += (section.empty() ? "" : "\n") + std::string("[") + sec + "]\n";
      section = sec;
    }
    out += name.substr(dot + 1) + " = " + valueText(s, k) + "\n";
  }
  return out;
}

std::vector<std::string> scenarioKeys() {
  std::vector<std::string> v;
  for (const Key& k : keys()) v.push_back(k.name);
  return v;
}

namespace {

// A bound as the docs write it: 1e12, 0.49, 1000.
std::string boundText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string t = buf;
  const std::size_t e = t.find("e+");
  if (e != std::string::npos) {
    std::size_t digits = e + 2;
    while (digits + 1 < t.size() && t[digits] == '0') ++digits;
    t = t.substr(0, e) + "e" + t.substr(digits);
  }
  return t;
}

}  // namespace

std::string keyRange(const std::string& name) {
  const Key* k = findKey(name);
  if (!k) return "";
  switch (k->kind) {
    case Kind::kDouble:
    case Kind::kInt:
    case Kind::kInt64:
    case Kind::kInt3:
    case Kind::kDouble3:
      return k->lo_open ? "> " + boundText(k->lo) + ", ≤ " + boundText(k->hi)
                        : boundText(k->lo) + "–" + boundText(k->hi);
    default: return "";
  }
}

}  // namespace qs::app
