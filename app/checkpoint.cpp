#include "app/checkpoint.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "app/atomic_file.h"
#include "app/error.h"

namespace qs::app {

namespace {

constexpr char kMagicSim[8] = {'Q', 'S', 'C', 'K', 'P', 'T', '0', '3'};
constexpr char kMagicSpec[8] = {'Q', 'S', 'S', 'P', 'E', 'C', '0', '2'};

struct Writer {
  std::string out;
  template <class T>
  void pod(const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out += s;
  }
};

struct Reader {
  const std::string& in;
  std::size_t pos = 0;
  std::string path;
  void need(std::size_t n) {
    if (pos + n > in.size()) throw InputError(path + ": checkpoint is truncated or damaged");
  }
  template <class T>
  void pod(T& v) {
    need(sizeof v);
    std::memcpy(static_cast<void*>(&v), in.data() + pos, sizeof v);
    pos += sizeof v;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    if (n > in.size()) throw InputError(path + ": checkpoint is truncated or damaged");
    need(n * sizeof(T));
    v.resize(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), in.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
  }
  void str(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    need(n);
    s.assign(in.data() + pos, n);
    pos += n;
  }
};

void putState(Writer& w, const core::State& s) {
  w.pod(s.time);
  w.pod(s.step);
  w.vec(s.radius);
  w.vec(s.mass);
  w.vec(s.inertia);
  w.vec(s.type);
  w.vec(s.x);
  w.vec(s.v);
  w.vec(s.w);
  w.vec(s.force);
  w.vec(s.torque);
  w.vec(s.travel);
  w.vec(s.contacts.offset);
  w.vec(s.contacts.partner);
  w.vec(s.contacts.spring);
  w.vec(s.contacts.x_ref);
  w.vec(s.wall_spring);
  const core::FluidState& f = s.fluid;
  w.vec(f.pressure);
  w.vec(f.pore_volume);
  w.vec(f.water_volume);
  for (const auto& ff : f.face_flow) w.vec(ff);
  for (const auto& ff : f.low_face_flow) w.vec(ff);
  w.pod(f.boundary_inflow);
  w.pod(f.source_inflow);
  w.pod(f.initial_water);
  w.pod(f.time);
  std::ostringstream rng;
  rng << s.rng;
  w.str(rng.str());
}

void getState(Reader& r, core::State& s) {
  r.pod(s.time);
  r.pod(s.step);
  r.vec(s.radius);
  r.vec(s.mass);
  r.vec(s.inertia);
  r.vec(s.type);
  r.vec(s.x);
  r.vec(s.v);
  r.vec(s.w);
  r.vec(s.force);
  r.vec(s.torque);
  r.vec(s.travel);
  r.vec(s.contacts.offset);
  r.vec(s.contacts.partner);
  r.vec(s.contacts.spring);
  r.vec(s.contacts.x_ref);
  r.vec(s.wall_spring);
  core::FluidState& f = s.fluid;
  r.vec(f.pressure);
  r.vec(f.pore_volume);
  r.vec(f.water_volume);
  for (auto& ff : f.face_flow) r.vec(ff);
  for (auto& ff : f.low_face_flow) r.vec(ff);
  r.pod(f.boundary_inflow);
  r.pod(f.source_inflow);
  r.pod(f.initial_water);
  r.pod(f.time);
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

void putLive(Writer& w, const LiveParameters& p) {
  w.pod(p.amplitude);
  w.pod(p.period);
  w.pod(p.confining_pressure);
  w.pod(p.vertical_stress);
  w.pod(p.permeability);
  w.pod(p.bulk_modulus);
  w.pod(p.friction);
  w.pod(p.injection_on);
  w.pod(p.injection_cell);
}

void getLive(Reader& r, LiveParameters& p) {
  r.pod(p.amplitude);
  r.pod(p.period);
  r.pod(p.confining_pressure);
  r.pod(p.vertical_stress);
  r.pod(p.permeability);
  r.pod(p.bulk_modulus);
  r.pod(p.friction);
  r.pod(p.injection_on);
  r.pod(p.injection_cell);
}

void putRows(Writer& w, const History& h) {
  w.pod<std::uint64_t>(h.rows.size());
  for (const HistoryRow& r : h.rows) {
    w.pod(r.time);
    w.pod(r.phase);
    w.pod(r.shear_displacement);
    w.pod(r.shear_stress_base);
    w.pod(r.sigma_v_eff);
    w.pod(r.p_eff);
    w.pod(r.q);
    w.pod(r.u_mean);
    w.pod(r.r_u);
    w.pod(r.void_ratio);
    w.pod(r.kinetic_energy);
    w.pod(r.water_volume);
    w.pod(r.coordination);
    w.pod(r.strip_dz_mean);
    w.vec(r.probe_u);
    w.vec(r.probe_e);
  }
}

void getRows(Reader& rd, History& h) {
  std::uint64_t n = 0;
  rd.pod(n);
  if (n > rd.in.size()) throw InputError(rd.path + ": checkpoint is truncated or damaged");
  h.rows.resize(n);
  for (HistoryRow& r : h.rows) {
    rd.pod(r.time);
    rd.pod(r.phase);
    rd.pod(r.shear_displacement);
    rd.pod(r.shear_stress_base);
    rd.pod(r.sigma_v_eff);
    rd.pod(r.p_eff);
    rd.pod(r.q);
    rd.pod(r.u_mean);
    rd.pod(r.r_u);
    rd.pod(r.void_ratio);
    rd.pod(r.kinetic_energy);
    rd.pod(r.water_volume);
    rd.pod(r.coordination);
    rd.pod(r.strip_dz_mean);
    rd.vec(r.probe_u);
    rd.vec(r.probe_e);
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": checkpoint not found");
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

void checkMagic(Reader& r, const char (&magic)[8]) {
  char m[8];
  r.need(8);
  std::memcpy(m, r.in.data(), 8);
  r.pos = 8;
  if (std::memcmp(m, magic, 8) != 0) throw InputError(r.path + ": not a quicksand checkpoint of this version");
}

}  // namespace

void writeCheckpoint(const Simulation& sim, const std::string& path) {
  Writer w;
  w.out.append(kMagicSim, 8);
  w.str(resolvedToml(sim.scenario));
  putState(w, sim.state);
  const Controller& c = sim.control;
  w.pod(c.phase);
  w.pod(c.phase_start_step);
  w.pod(c.shear_phase);
  w.pod(c.shear_displacement);
  w.pod(c.sigma_v0);
  w.pod(c.void_ratio0);
  w.pod(c.specimen_top);
  w.pod(c.plate_level);
  w.pod(c.plate_travel0);
  w.pod(c.stress_lo);
  w.pod(c.stress_hi);
  w.pod(c.liquefied);
  w.vec(c.strip);
  w.vec(c.strip_travel0);
  w.vec(c.strip_x0);
  putLive(w, sim.live);
  putLive(w, sim.applied);
  putRows(w, sim.history);
  writeFileAtomically(path, w.out);
}

void readCheckpoint(Simulation& sim, const std::string& path) {
  const std::string bytes = slurp(path);
  Reader r{bytes, 0, path};
  checkMagic(r, kMagicSim);
  std::string toml;
  r.str(toml);
  if (toml != resolvedToml(sim.scenario)) {
    throw InputError(path + ": checkpoint was written by a run of another scenario (or other --set values); "
                            "expected the scenario this run resolves to");
  }
  getState(r, sim.state);
  Controller& c = sim.control;
  r.pod(c.phase);
  r.pod(c.phase_start_step);
  r.pod(c.shear_phase);
  r.pod(c.shear_displacement);
  r.pod(c.sigma_v0);
  r.pod(c.void_ratio0);
  r.pod(c.specimen_top);
  r.pod(c.plate_level);
  r.pod(c.plate_travel0);
  r.pod(c.stress_lo);
  r.pod(c.stress_hi);
  r.pod(c.liquefied);
  r.vec(c.strip);
  r.vec(c.strip_travel0);
  r.vec(c.strip_x0);
  getLive(r, sim.live);
  getLive(r, sim.applied);
  getRows(r, sim.history);
  if (r.pos != bytes.size()) throw InputError(path + ": checkpoint has trailing bytes (damaged file)");
  sim.ws = core::Workspace{};
  sim.packed_pending = false;
  configureModel(sim);
}

void writeSpecimen(const core::State& state, const std::string& path) {
  Writer w;
  w.out.append(kMagicSpec, 8);
  putState(w, state);
  writeFileAtomically(path, w.out);
}

std::string specimenFormat() { return std::string(kMagicSpec, 8); }

core::State readSpecimen(const std::string& path) {
  const std::string bytes = slurp(path);
  Reader r{bytes, 0, path};
  checkMagic(r, kMagicSpec);
  core::State s;
  getState(r, s);
  if (r.pos != bytes.size()) throw InputError(path + ": specimen file has trailing bytes (damaged file)");
  return s;
}

}  // namespace qs::app
