#include "app/io/checkpoint.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "app/io/atomic_file.h"
#include "app/io/bytes.h"
#include "app/io/scenario_file.h"
#include "app/sim/error.h"
#include "core/measure.h"

namespace qs::app {

namespace {

constexpr char kMagicSim[8] = {'Q', 'S', 'C', 'K', 'P', 'T', '0', '9'};
constexpr char kMagicSpec[8] = {'Q', 'S', 'S', 'P', 'E', 'C', '0', '4'};
// Every file ends in the FNV-1a hash of the bytes before it: a flipped bit, a truncation or a
// file of another kind is refused before any of it is believed.
constexpr std::size_t kChecksumBytes = sizeof(std::uint64_t);

// Each record's fields, in file order, listed once for both directions: `io` is a ByteWriter
// (with const records) or a ByteReader.
template <class IO, class S>
void stateFields(IO& io, S& s) {
  io.pod(s.time);
  io.pod(s.step);
  io.vec(s.radius);
  io.vec(s.mass);
  io.vec(s.inertia);
  io.vec(s.type);
  io.vec(s.x);
  io.vec(s.v);
  io.vec(s.w);
  io.vec(s.force);
  io.vec(s.torque);
  io.vec(s.travel);
  io.vec(s.contacts.offset);
  io.vec(s.contacts.partner);
  io.vec(s.contacts.spring);
  io.vec(s.contacts.x_ref);
  io.vec(s.wall_spring);
  auto& f = s.fluid;
  io.vec(f.pressure);
  io.vec(f.pore_volume);
  io.vec(f.water_volume);
  for (auto& ff : f.face_flow) io.vec(ff);
  for (auto& ff : f.low_face_flow) io.vec(ff);
  io.vec(f.face_solid_area);
  io.pod(f.boundary_inflow);
  io.pod(f.source_inflow);
  io.pod(f.initial_water);
  io.pod(f.time);
}

template <class IO, class C>
void controllerFields(IO& io, C& c) {
  io.pod(c.phase);
  io.pod(c.phase_before_done);
  io.pod(c.phase_start_step);
  io.pod(c.shear_phase);
  io.pod(c.shear_displacement);
  io.pod(c.u0);
  io.pod(c.sigma_v0);
  io.pod(c.sigma_v0_measured);
  io.pod(c.void_ratio0);
  io.pod(c.e0_test);
  io.pod(c.solid_volume0);
  io.pod(c.critical_gradient);
  io.pod(c.specimen_top);
  io.pod(c.plate_level);
  io.vec(c.water_boundary_reference);
  io.vec(c.side_entry);
  io.pod(c.stress_lo);
  io.pod(c.stress_hi);
  io.pod(c.liquefied);
  io.vec(c.gauge);
  io.vec(c.gauge_z0);
  io.vec(c.surface);
  io.vec(c.strip);
  io.vec(c.strip_travel0);
  io.vec(c.strip_x0);
}

// The live parameters, by their table (app/sim/live.h), each as a double.
void liveFields(ByteWriter& w, const LiveParameters& p) {
  for (const LiveParameter& row : liveParameters()) w.pod(row.get(p));
}
void liveFields(ByteReader& r, LiveParameters& p) {
  for (const LiveParameter& row : liveParameters()) {
    double v = 0.0;
    r.pod(v);
    row.set(p, v);
  }
}

template <class IO, class R>
void rowFields(IO& io, R& r) {
  forEachColumn(r, [&](const char*, auto& v) { io.pod(v); });
  io.vec(r.probe_u);
  io.vec(r.probe_e);
}

void putState(ByteWriter& w, const core::State& s) {
  stateFields(w, s);
  std::ostringstream rng;
  rng << s.rng;
  w.str(rng.str());
}

void getState(ByteReader& r, core::State& s) {
  stateFields(r, s);
  std::string rng;
  r.str(rng);
  std::istringstream in(rng);
  in >> s.rng;
  const std::size_t n = s.x.size();
  if (s.radius.size() != n || s.mass.size() != n || s.type.size() != n || s.v.size() != n ||
      s.travel.size() != n || s.contacts.partner.size() != s.contacts.spring.size() ||
      (!s.contacts.x_ref.empty() && s.contacts.x_ref.size() != n)) {
    throw InputError(r.path + ": checkpoint arrays disagree in length (damaged file)");
  }
}

void putRows(ByteWriter& w, const History& h) {
  w.pod<std::uint64_t>(h.rows.size());
  for (const HistoryRow& r : h.rows) rowFields(w, r);
}

void getRows(ByteReader& rd, History& h) {
  std::uint64_t n = 0;
  rd.pod(n);
  if (n > rd.in.size()) throw InputError(rd.path + ": checkpoint is truncated or damaged");
  h.rows.resize(n);
  for (HistoryRow& r : h.rows) rowFields(rd, r);
}

// The file's bytes less its checksum, once the checksum holds. Only a regular file is read
// (a link to /dev/zero would never end).
std::string slurp(const std::string& path, const char* what) {
  std::string bytes = readWholeFile(path, what);
  if (bytes.size() < 8 + kChecksumBytes) throw InputError(path + ": " + what + " is truncated or damaged");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - kChecksumBytes, kChecksumBytes);
  bytes.resize(bytes.size() - kChecksumBytes);
  if (core::fnv1a(bytes.data(), bytes.size()) != stored) {
    throw InputError(path + ": " + what + " is damaged (its checksum does not match its contents)");
  }
  return bytes;
}

void writeWithChecksum(const std::string& path, ByteWriter& w) {
  w.pod(core::fnv1a(w.out.data(), w.out.size()));
  writeFileAtomically(path, w.out);
}

void checkMagic(ByteReader& r, const char (&magic)[8]) {
  char m[8];
  r.need(8);
  std::memcpy(m, r.in.data(), 8);
  r.pos = 8;
  if (std::memcmp(m, magic, 8) != 0) throw InputError(r.path + ": not a quicksand checkpoint of this version");
}

// A resolved scenario's keys, "section.key" -> its value's text (a value that runs over several
// lines keeps them all).
std::vector<std::pair<std::string, std::string>> resolvedKeys(const std::string& toml) {
  std::vector<std::pair<std::string, std::string>> keys;
  std::istringstream in(toml);
  std::string section;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t eq = line.find(" = ");
    if (line[0] == '[' && eq == std::string::npos) {
      section = line.substr(1, line.find(']') - 1);
    } else if (eq != std::string::npos && line[0] != ' ') {
      keys.emplace_back(section + "." + line.substr(0, eq), line.substr(eq + 3));
    } else if (!keys.empty()) {
      keys.back().second += "\n" + line;
    }
  }
  return keys;
}

}  // namespace

std::string keyChangingTheRun(const std::string& written, const std::string& now) {
  // What the run may change on resuming: the threads (which change no bit), where the run ends,
  // how often it checkpoints or writes VTK frames, where specimens are cached.
  static const char* const kFree[] = {"time.threads",      "time.end_time",      "cyclic.cycles",
                                      "time.checkpoint_steps", "time.vtk_interval", "specimen.cache_dir"};
  const auto a = resolvedKeys(written);
  const auto b = resolvedKeys(now);
  const auto free = [](const std::string& k) {
    return std::find(std::begin(kFree), std::end(kFree), k) != std::end(kFree);
  };
  for (const auto& [key, value] : a) {
    if (free(key)) continue;
    const auto it = std::find_if(b.begin(), b.end(), [&](const auto& kv) { return kv.first == key; });
    if (it == b.end()) return "checkpoint was written with " + key + " = " + value + ", which this run does not have";
    if (it->second != value) {
      std::string may;
      for (const char* k : kFree) may += std::string(may.empty() ? "" : ", ") + k;
      return "checkpoint was written with " + key + " = " + value + ", this run has " + key + " = " + it->second +
             " (a resumed run may change only " + may + ")";
    }
  }
  for (const auto& [key, value] : b) {
    if (free(key)) continue;
    if (std::none_of(a.begin(), a.end(), [&](const auto& kv) { return kv.first == key; })) {
      return "this run has " + key + " = " + value + ", which the checkpoint's run did not have";
    }
  }
  return "";
}

void writeCheckpoint(const Simulation& sim, const std::string& path) {
  ByteWriter w;
  w.out.append(kMagicSim, 8);
  w.str(resolvedToml(sim.scenario));
  putState(w, sim.state);
  controllerFields(w, sim.control);
  liveFields(w, sim.live);
  liveFields(w, sim.applied);
  putRows(w, sim.history);
  writeWithChecksum(path, w);
}

void readCheckpoint(Simulation& sim, const std::string& path) {
  const std::string bytes = slurp(path, "checkpoint");
  ByteReader r{bytes, 0, path};
  checkMagic(r, kMagicSim);
  std::string toml;
  r.str(toml);
  const std::string differs = keyChangingTheRun(toml, resolvedToml(sim.scenario));
  if (!differs.empty()) throw InputError(path + ": " + differs);
  getState(r, sim.state);
  controllerFields(r, sim.control);
  liveFields(r, sim.live);
  liveFields(r, sim.applied);
  getRows(r, sim.history);
  if (r.pos != bytes.size()) throw InputError(path + ": checkpoint has trailing bytes (damaged file)");
  sim.ws = core::Workspace{};
  sim.packed_pending = false;
  configureModel(sim);
}

void writeSpecimen(const core::State& state, const std::string& path) {
  ByteWriter w;
  w.out.append(kMagicSpec, 8);
  putState(w, state);
  writeWithChecksum(path, w);
}

std::string specimenFormat() { return std::string(kMagicSpec, 8); }

core::State readSpecimen(const std::string& path) {
  const std::string bytes = slurp(path, "specimen file");
  ByteReader r{bytes, 0, path};
  checkMagic(r, kMagicSpec);
  core::State s;
  getState(r, s);
  if (r.pos != bytes.size()) throw InputError(path + ": specimen file has trailing bytes (damaged file)");
  return s;
}

}  // namespace qs::app
