// replay.qsr: a finished (or running, or crashed) run's state at every output row, compact enough
// to scrub through in the window (`quicksand gui DIR`). What `run` writes beside history.csv.
//
// Layout (native byte order, for the same build on the same machine, as checkpoint.qs):
//   "QSREPL01"                           format tag (8 bytes; a new layout gets a new tag)
//   block: the header                    written once, when the file starts
//   block: a record                      appended at every record_every-th output row
//   ...
// A block is its payload's length (u64), the payload (app/io/bytes.h's values) and the FNV-1a
// hash of length and payload (u64). Each record is appended and flushed whole, so a run killed
// mid-write leaves every earlier record readable: the reader takes every whole block whose
// checksum holds and ignores what follows the first that is short or fails (and says so).
//
// The header: the scenario's name, the element count and radii (m), the region (core::Domain),
// the pore-water grid (core::CellGrid; fluid = false: a dry run, no cell arrays), the walls, dt,
// the output interval and how many output rows a record stands for. A record: time (s, the
// test's clock as history.csv's), step, phase (app/sim/simulation.h Phase), liquefied, the r_u
// basis (sigma_v0, u0, Pa), then as float32: positions (3n, m), travel (3n, m: the unwrapped
// displacement since the specimen was made; the window shows it since the first record), per
// cell excess pore pressure (Pa) and void ratio (-); the element types (n bytes, as the sides
// gain elements during cyclic torsion). Velocities, forces and contacts are not kept.
//
// The file holds the test (or the packing scenario's packing), as the VTK series: a run that
// packs first starts it when the test begins.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/sim/simulation.h"
#include "core/domain.h"
#include "core/pore_model.h"
#include "core/wall.h"

namespace qs::app {

inline constexpr const char* kReplayFileName = "replay.qsr";
// The size above which records are thinned: a run whose records would come to more keeps
// every k-th output row, k the least whole number that brings the estimate under it.
inline constexpr double kReplayBudgetBytes = 200.0e6;

struct ReplayHeader {
  std::string scenario_name;
  std::uint64_t n_elements = 0;
  std::vector<float> radius;           // m, per element
  core::Domain domain;
  bool fluid = false;                  // the records carry cell arrays
  core::CellGrid grid;
  std::vector<core::Wall> walls;
  double dt = 0.0;                     // s
  double output_interval = 0.0;        // s, history.csv's
  std::int64_t record_every = 1;       // output rows per record
};

struct ReplayRecord {
  double time = 0.0;                   // s
  std::int64_t step = 0;
  std::int32_t phase = 0;              // Phase
  std::uint8_t liquefied = 0;
  double sigma_v0 = 0.0, u0 = 0.0;     // Pa, the r_u basis (Controller)
  std::vector<float> x;                // m, 3 per element
  std::vector<float> travel;           // m, 3 per element
  std::vector<std::uint8_t> type;      // core::ElementType per element
  std::vector<float> pressure;         // Pa, per cell (empty in a dry run)
  std::vector<float> void_ratio;       // -, per cell
};

struct ReplayData {
  ReplayHeader header;
  std::vector<ReplayRecord> records;   // in file order, times increasing
  std::vector<std::uint64_t> record_end;  // byte offset just past each record
  std::uint64_t header_end = 0;        // byte offset just past the header
  // Empty when every byte was read; else what was ignored after the last whole record (a torn
  // tail or a record whose checksum fails) and where.
  std::string problem;
};

// The header and record of sim now (the writer's and the tests' one way to make them).
ReplayHeader replayHeader(const Simulation& sim, std::int64_t record_every);
ReplayRecord replayRecord(const Simulation& sim);

// Bytes of one record of sim, and the record_every that keeps a whole run under
// kReplayBudgetBytes (the records of end_time / output_interval output rows, cyclic torsion's
// cycles included through end_time as the run ends at the earlier).
std::uint64_t replayRecordBytes(const Simulation& sim);
std::int64_t replayRecordEvery(const Simulation& sim);

// Reads path. Throws InputError naming the file when it is missing, not a replay file of this
// version, or its header is damaged; damaged records after the header end the records (problem).
ReplayData readReplay(const std::string& path);

// Appends a run's records to path (dir/replay.qsr), each flushed whole.
class ReplayWriter {
 public:
  // Starts path afresh with sim's header (truncating an older file); no record yet.
  ReplayWriter(std::string path, const Simulation& sim);
  // A resumed run: keeps the existing file's records before the checkpoint's step (sim's), cuts
  // the file after them and appends from there, starting with sim's record if the file had one
  // at that step. An absent, foreign or damaged file, or one of another element count, is
  // started afresh with sim's record instead.
  static ReplayWriter resume(std::string path, const Simulation& sim);
  // Appends sim's record if sim is on a record's output row (or `force`: the test's first
  // state, the run's last) and its step was not recorded yet. Throws std::runtime_error when the
  // file cannot be written.
  void write(const Simulation& sim, bool force = false);
  std::size_t records() const { return records_; }

 private:
  ReplayWriter() = default;
  void start(const Simulation& sim);
  std::string path_;
  std::int64_t record_steps_ = 1;   // steps between records
  std::int64_t last_step_ = -1;     // step of the last record written
  std::size_t records_ = 0;
};

}  // namespace qs::app
