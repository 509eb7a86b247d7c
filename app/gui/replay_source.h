// A finished run as the window's snapshot source (source.h): `quicksand gui DIR` opens
// DIR/replay.qsr (app/io/replay_file.h), DIR/scenario.toml and DIR/history.csv. Each record
// becomes the Snapshot the live window draws: a Simulation whose model holds the file's region,
// grid and walls and whose state holds the record's positions, travel, types and cell arrays
// (each cell's pore volume from its void ratio, so core::cellVoidRatio gives it back), so that
// the view, the inspector and the colouring read it as they read a live one. Velocities and
// forces are not in the file: they read zero, and the speed quantity is not offered.
//
// The Controls mean here: playing advances steps_per_frame records per frame (pausing at the
// last), single_steps moves that many records on, reset goes back to the first; edits and
// rebuilds do nothing. The plots show history.csv up to the record's time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/gui/controls.h"
#include "app/gui/history.h"
#include "app/gui/sim_thread.h"
#include "app/gui/source.h"
#include "app/io/csv_table.h"
#include "app/io/replay_file.h"
#include "app/view/quantity.h"

namespace qs::app {

// The replay folder `arg` names (a folder, or the replay.qsr in it), or "" when arg is a
// built-in scenario's name (even with a folder of that name here) or neither (a scenario file).
std::string replayFolder(const std::string& arg);

class ReplaySource : public SnapshotSource {
 public:
  // Opens dir at the last record at or before `at` seconds (at < 0: the last record). Throws
  // InputError naming the file when replay.qsr or scenario.toml is missing or damaged, or the
  // file holds no whole record.
  explicit ReplaySource(const std::string& dir, double at = -1.0);

  void requestFrame() override;
  bool takeSnapshot(Snapshot& out) override;
  void editControls(const std::function<void(Controls&)>& f) override;
  Controls peekControls() override { return controls_; }
  void setProbes(const std::vector<Cell>& probes) override;

  std::size_t count() const { return data_.records.size(); }
  std::size_t index() const { return index_; }
  double time(std::size_t i) const { return data_.records[i].time; }
  // Moves to record i, clamped into the records.
  void seek(std::ptrdiff_t i);
  const std::string& dir() const { return dir_; }
  // What was ignored at the file's end (a torn tail, a damaged record), or "".
  const std::string& problem() const { return data_.problem; }
  // Whether the records hold what q colours by.
  bool holds(Quantity q) const;

  // The plots' series up to the current record's time: history.csv's columns, the probe cells'
  // from history.csv where it has them and from the records for the cells picked here.
  void historyUpTo(GuiHistory& h) const;
  // Per element, its travel at the first record: displacement counts from the test's start.
  const std::vector<core::Vec3>& travelReference() const { return travel0_; }

 private:
  void fill(Snapshot& s);
  void rebuildProbeSeries();

  std::string dir_;
  ReplayData data_;
  Simulation base_;           // scenario and model of every snapshot, radii in the state
  CsvTable history_;          // history.csv (no rows when the run wrote none)
  std::vector<std::size_t> row_record_;  // per history row: its record, or count() if none
  std::vector<core::Vec3> travel0_;
  Controls controls_;
  std::size_t index_ = 0;
  std::size_t shown_ = ~std::size_t{0};  // the index last taken as a snapshot
  bool probes_changed_ = true;
  std::uint64_t serial_ = 0;
  std::vector<Cell> probes_;
  std::vector<std::vector<double>> probe_u_, probe_e_;  // per probe, per history row
};

}  // namespace qs::app
