#include "app/io/replay_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>

#include "app/io/bytes.h"
#include "app/sim/error.h"
#include "core/measure.h"
#include "core/pore_water.h"

namespace qs::app {

namespace {

constexpr char kMagic[8] = {'Q', 'S', 'R', 'E', 'P', 'L', '0', '1'};
constexpr std::size_t kFrameBytes = 2 * sizeof(std::uint64_t);  // a block's length and checksum
constexpr const char* kWhat = "replay file";
constexpr std::uint64_t kMaxWalls = 64;  // a header claiming more is damaged

// A block: the payload's length, the payload, the FNV-1a hash of both.
std::string block(const std::string& payload) {
  ByteWriter w;
  w.pod<std::uint64_t>(payload.size());
  w.out += payload;
  w.pod(core::fnv1a(w.out.data(), w.out.size()));
  return std::move(w.out);
}

// The payload of the block at `pos` and the offset past it; false when the block is short or
// its checksum fails (`why` says which).
bool readBlock(const std::string& in, std::size_t pos, std::string_view& payload, std::size_t& next,
               const char*& why) {
  if (in.size() - pos < kFrameBytes) {
    why = "is cut short";
    return false;
  }
  std::uint64_t n = 0;
  std::memcpy(&n, in.data() + pos, sizeof n);
  if (n > in.size() - pos - kFrameBytes) {
    why = "is cut short";
    return false;
  }
  const std::size_t body = pos + sizeof n;
  std::uint64_t stored = 0;
  std::memcpy(&stored, in.data() + body + n, sizeof stored);
  if (core::fnv1a(in.data() + pos, sizeof n + n) != stored) {
    why = "fails its checksum";
    return false;
  }
  payload = std::string_view(in.data() + body, n);
  next = body + n + sizeof stored;
  return true;
}

// Each part's fields in file order, for both directions: `io` is a ByteWriter (const parts) or
// a ByteReader.
// Field by field (no struct's padding in the file, so that equal runs write equal bytes).
template <class IO, class H>
void headerFields(IO& io, H& h) {
  fields(io, h.scenario_name, h.n_elements, h.radius, h.domain.lo, h.domain.hi, h.domain.periodic, h.fluid,
         h.grid.origin, h.grid.width, h.grid.n, h.grid.periodic);
  std::uint64_t walls = h.walls.size();
  io.pod(walls);
  if constexpr (!std::is_const_v<H>) {
    if (walls > kMaxWalls) throw InputError(io.path + ": replay file's header is inconsistent (damaged file)");
    h.walls.resize(walls);
  }
  for (auto& w : h.walls) fields(io, w.point, w.normal, w.velocity, w.active);
  fields(io, h.dt, h.output_interval, h.record_every);
}

template <class IO, class R>
void recordFields(IO& io, R& r) {
  fields(io, r.time, r.step, r.phase, r.liquefied, r.sigma_v0, r.u0, r.x, r.travel, r.type, r.pressure,
         r.void_ratio);
}

void putVec3s(const std::vector<core::Vec3>& v, std::vector<float>& out) {
  out.resize(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int a = 0; a < 3; ++a) out[3 * i + a] = static_cast<float>(v[i][a]);
  }
}

// Writes bytes to path (fopen mode "wb": afresh, "ab": at its end) and flushes them.
void append(const std::string& path, const std::string& bytes, const char* mode) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throw std::runtime_error("cannot write " + path);
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool flushed = std::fflush(f) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !flushed || !closed) throw std::runtime_error("cannot write " + path);
}

}  // namespace

ReplayHeader replayHeader(const Simulation& sim, std::int64_t record_every) {
  ReplayHeader h;
  h.scenario_name = sim.scenario.name;
  h.n_elements = sim.state.size();
  h.radius.assign(sim.state.radius.begin(), sim.state.radius.end());
  h.domain = sim.model.domain;
  h.fluid = sim.model.fluid.enabled && sim.state.fluid.pressure.size() ==
                                           static_cast<std::size_t>(sim.model.fluid.grid.count());
  h.grid = sim.model.fluid.grid;
  h.walls = sim.model.walls;
  h.dt = sim.scenario.dt;
  h.output_interval = sim.scenario.output_interval;
  h.record_every = record_every;
  return h;
}

ReplayRecord replayRecord(const Simulation& sim) {
  const core::State& st = sim.state;
  ReplayRecord r;
  r.time = st.time;
  r.step = st.step;
  r.phase = static_cast<std::int32_t>(sim.control.phase);
  r.liquefied = sim.control.liquefied ? 1 : 0;
  r.sigma_v0 = sim.control.sigma_v0;
  r.u0 = sim.control.u0;
  putVec3s(st.x, r.x);
  putVec3s(st.travel, r.travel);
  r.type.resize(st.size());
  for (std::size_t i = 0; i < st.size(); ++i) r.type[i] = static_cast<std::uint8_t>(st.type[i]);
  const core::FluidModel& fm = sim.model.fluid;
  const int cells = fm.grid.count();
  if (fm.enabled && st.fluid.pressure.size() == static_cast<std::size_t>(cells) &&
      st.fluid.pore_volume.size() == static_cast<std::size_t>(cells)) {
    r.pressure.assign(st.fluid.pressure.begin(), st.fluid.pressure.end());
    r.void_ratio.resize(cells);
    for (int c = 0; c < cells; ++c) r.void_ratio[c] = static_cast<float>(core::cellVoidRatio(fm, st.fluid, c));
  }
  return r;
}

std::uint64_t replayRecordBytes(const Simulation& sim) {
  const ReplayRecord r = replayRecord(sim);
  ByteWriter w;
  recordFields(w, r);
  return w.out.size() + kFrameBytes;
}

std::int64_t replayRecordEvery(const Simulation& sim) {
  const Scenario& s = sim.scenario;
  const double rows = std::floor(s.end_time / s.output_interval) + 1.0;
  const double bytes = rows * static_cast<double>(replayRecordBytes(sim));
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(bytes / kReplayBudgetBytes)));
}

ReplayData readReplay(const std::string& path) {
  const std::string in = readWholeFile(path, kWhat);
  if (in.size() < sizeof kMagic || std::memcmp(in.data(), kMagic, sizeof kMagic) != 0) {
    throw InputError(path + ": not a quicksand replay file of this version (expected the replay.qsr "
                            "that `quicksand run` writes)");
  }
  ReplayData d;
  std::string_view payload;
  std::size_t pos = sizeof kMagic, next = 0;
  const char* why = "";
  if (!readBlock(in, pos, payload, next, why)) {
    throw InputError(path + ": replay file's header " + why + " (damaged file)");
  }
  ByteReader hr{in, static_cast<std::size_t>(payload.data() - in.data()), path, kWhat, next - sizeof(std::uint64_t)};
  headerFields(hr, d.header);
  const ReplayHeader& h = d.header;
  if (hr.pos != hr.end || h.radius.size() != h.n_elements || h.record_every < 1 ||
      (h.fluid && h.grid.n.minCoeff() < 1)) {
    throw InputError(path + ": replay file's header is inconsistent (damaged file)");
  }
  d.header_end = next;
  pos = next;
  const std::size_t n = h.n_elements;
  const std::size_t cells = h.fluid ? static_cast<std::size_t>(h.grid.count()) : 0;
  while (pos < in.size()) {
    const std::size_t index = d.records.size();
    char where[96];
    std::snprintf(where, sizeof where, "record %zu (at byte %zu)", index + 1, pos);
    if (!readBlock(in, pos, payload, next, why)) {
      d.problem = path + ": " + where + " " + why + "; the " + std::to_string(index) +
                  " records before it are shown, the last " + std::to_string(in.size() - pos) +
                  " bytes ignored";
      break;
    }
    ReplayRecord r;
    ByteReader rr{in, static_cast<std::size_t>(payload.data() - in.data()), path, kWhat,
                  next - sizeof(std::uint64_t)};
    bool whole = true;
    try {
      recordFields(rr, r);
    } catch (const InputError&) {
      whole = false;
    }
    whole = whole && rr.pos == rr.end && r.x.size() == 3 * n && r.travel.size() == 3 * n &&
            r.type.size() == n && r.pressure.size() == cells && r.void_ratio.size() == cells &&
            (d.records.empty() || r.step > d.records.back().step);
    if (!whole) {
      d.problem = path + ": " + where + " does not fit the header; the " + std::to_string(index) +
                  " records before it are shown";
      break;
    }
    d.records.push_back(std::move(r));
    d.record_end.push_back(next);
    pos = next;
  }
  return d;
}

ReplayWriter::ReplayWriter(std::string path, const Simulation& sim) : path_(std::move(path)) { start(sim); }

void ReplayWriter::start(const Simulation& sim) {
  const std::int64_t every = replayRecordEvery(sim);
  record_steps_ = every * stepsIn(sim.scenario.output_interval, sim.scenario.dt);
  const ReplayHeader h = replayHeader(sim, every);
  ByteWriter w;
  headerFields(w, h);
  const std::filesystem::path p(path_);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  append(path_, std::string(kMagic, sizeof kMagic) + block(w.out), "wb");
  last_step_ = -1;
  records_ = 0;
}

ReplayWriter ReplayWriter::resume(std::string path, const Simulation& sim) {
  ReplayWriter rw;
  rw.path_ = std::move(path);
  ReplayData d;
  try {
    d = readReplay(rw.path_);
  } catch (const InputError&) {
    rw.start(sim);
    rw.write(sim, true);
    return rw;
  }
  if (d.header.n_elements != sim.state.size()) {
    rw.start(sim);
    rw.write(sim, true);
    return rw;
  }
  // Records before the checkpoint's step are kept; the resumed run writes the later ones again,
  // and the one at its step from the resumed state (a finished run reopened under a later end
  // is no longer done there).
  std::size_t keep = 0;
  while (keep < d.records.size() && d.records[keep].step < sim.state.step) ++keep;
  const bool at_checkpoint = keep < d.records.size() && d.records[keep].step == sim.state.step;
  std::filesystem::resize_file(rw.path_, keep ? d.record_end[keep - 1] : d.header_end);
  rw.record_steps_ = d.header.record_every * stepsIn(d.header.output_interval, d.header.dt);
  rw.last_step_ = keep ? d.records[keep - 1].step : -1;
  rw.records_ = keep;
  rw.write(sim, at_checkpoint || keep == 0);
  return rw;
}

void ReplayWriter::write(const Simulation& sim, bool force) {
  const std::int64_t step = sim.state.step;
  if (step <= last_step_ || (!force && step % record_steps_ != 0)) return;
  const ReplayRecord r = replayRecord(sim);
  ByteWriter w;
  recordFields(w, r);
  append(path_, block(w.out), "ab");
  last_step_ = step;
  ++records_;
}

}  // namespace qs::app
