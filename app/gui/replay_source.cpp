#include "app/gui/replay_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <type_traits>

#include "app/io/scenario_file.h"
#include "app/sim/error.h"

namespace qs::app {

namespace {

std::string cellLabel(const Cell& c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%d,%d,%d)", c.j, c.k, c.l);
  return buf;
}

std::string columnSuffix(const Cell& c) {
  return std::to_string(c.j) + "_" + std::to_string(c.k) + "_" + std::to_string(c.l);
}

core::Vec3 vec3At(const std::vector<float>& v, std::size_t i) {
  return core::Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
}

}  // namespace

std::string replayFolder(const std::string& arg) {
  namespace fs = std::filesystem;
  // A built-in scenario's name is that scenario even where a folder of that name lies here
  // (`quicksand gui demo` inside out/): "./demo" replays the folder.
  const std::vector<std::string> names = builtinScenarios();
  if (std::find(names.begin(), names.end(), arg) != names.end()) return "";
  std::error_code ec;
  if (fs::is_directory(arg, ec)) return arg;
  const fs::path p(arg);
  if (p.extension() == ".qsr" && p.filename() == kReplayFileName) {
    return p.has_parent_path() ? p.parent_path().string() : ".";
  }
  return "";
}

ReplaySource::ReplaySource(const std::string& dir, double at) : dir_(dir) {
  const std::string file = dir + "/" + kReplayFileName;
  if (!std::filesystem::exists(file)) {
    throw InputError(file + ": no replay file (`quicksand gui DIR` opens a folder that `quicksand run` "
                            "wrote; runs write replay.qsr unless --no-replay)");
  }
  data_ = readReplay(file);
  if (data_.records.empty()) {
    throw InputError(file + ": the replay file holds no whole record" +
                     (data_.problem.empty() ? std::string() : " (" + data_.problem + ")"));
  }
  const std::string toml = dir + "/scenario.toml";
  if (!std::filesystem::exists(toml)) throw InputError(toml + ": not found (a run folder holds its resolved scenario)");
  base_.scenario = readScenario(toml, {});
  const ReplayHeader& h = data_.header;
  base_.model.domain = h.domain;
  base_.model.walls = h.walls;
  base_.model.dt = h.dt;
  base_.model.fluid.enabled = h.fluid;
  base_.model.fluid.grid = h.grid;
  core::State& st = base_.state;
  const std::size_t n = h.n_elements;
  st.radius.assign(h.radius.begin(), h.radius.end());
  const core::Vec3 zero = core::Vec3::Zero();
  st.x.assign(n, zero);
  st.v.assign(n, zero);
  st.w.assign(n, zero);
  st.force.assign(n, zero);
  st.torque.assign(n, zero);
  st.travel.assign(n, zero);
  st.type.assign(n, core::ElementType{});
  char line[160];
  std::snprintf(line, sizeof line, ": %zu records from t = %.6g s to %.6g s", count(), time(0), time(count() - 1));
  base_.log.push_back("replay of " + dir + line);
  if (!data_.problem.empty()) base_.log.push_back(data_.problem);

  travel0_.resize(n);
  for (std::size_t i = 0; i < n; ++i) travel0_[i] = vec3At(data_.records.front().travel, i);

  const std::string csv = dir + "/history.csv";
  if (std::filesystem::exists(csv)) {
    history_ = readCsvTable(csv);
  } else {
    base_.log.push_back(csv + ": not found, so no plots");
  }
  // Each history row's record: the one at its time (a record stands for every record_every-th row).
  const int tcol = history_.col("time");
  const double tol = 0.5 * h.dt;
  row_record_.assign(history_.rows.size(), count());
  for (std::size_t r = 0; r < history_.rows.size() && tcol >= 0; ++r) {
    const double t = history_.rows[r][tcol];
    const auto it = std::lower_bound(data_.records.begin(), data_.records.end(), t - tol,
                                     [](const ReplayRecord& a, double v) { return a.time < v; });
    if (it != data_.records.end() && std::abs(it->time - t) <= tol) {
      row_record_[r] = static_cast<std::size_t>(it - data_.records.begin());
    }
  }

  controls_.playing = false;
  controls_.steps_per_frame = 1;
  index_ = count() - 1;
  if (at >= 0.0) {
    index_ = 0;
    while (index_ + 1 < count() && time(index_ + 1) <= at + tol) ++index_;
  }
  probes_ = base_.scenario.probes;
  rebuildProbeSeries();
}

void ReplaySource::seek(std::ptrdiff_t i) {
  const std::ptrdiff_t last = static_cast<std::ptrdiff_t>(count()) - 1;
  index_ = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, last));
}

void ReplaySource::requestFrame() {
  if (controls_.reset) seek(0);
  const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(index_);
  if (controls_.single_steps != 0) {
    seek(at + controls_.single_steps);
  } else if (controls_.playing) {
    seek(at + controls_.steps_per_frame);
    if (index_ + 1 >= count()) controls_.playing = false;
  }
  // What a live run would rebuild or edit has no meaning in a finished one.
  controls_.single_steps = 0;
  controls_.reset = controls_.restart_packed = false;
  controls_.switch_to.clear();
  controls_.pending.clear();
}

void ReplaySource::editControls(const std::function<void(Controls&)>& f) {
  const bool was_playing = controls_.playing;
  f(controls_);
  // Play at the last record plays from the first.
  if (!was_playing && controls_.playing && index_ + 1 >= count()) seek(0);
}

void ReplaySource::setProbes(const std::vector<Cell>& probes) {
  probes_ = probes;
  rebuildProbeSeries();
  probes_changed_ = true;
}

bool ReplaySource::takeSnapshot(Snapshot& out) {
  if (index_ == shown_ && !probes_changed_) return false;
  fill(out);
  shown_ = index_;
  probes_changed_ = false;
  return true;
}

bool ReplaySource::holds(Quantity q) const {
  switch (q) {
    case Quantity::kSpeed: return false;
    case Quantity::kPressure:
    case Quantity::kRu:
    case Quantity::kVoidRatio: return data_.header.fluid;
    default: return true;
  }
}

void ReplaySource::fill(Snapshot& s) {
  const ReplayRecord& r = data_.records[index_];
  s.serial = ++serial_;
  s.generation = 1;
  s.scenario_name = dir_;
  s.sim = base_;
  Simulation& sim = s.sim;
  core::State& st = sim.state;
  for (std::size_t i = 0; i < st.size(); ++i) {
    st.x[i] = vec3At(r.x, i);
    st.travel[i] = vec3At(r.travel, i);
    st.type[i] = static_cast<core::ElementType>(r.type[i]);
  }
  st.time = r.time;
  st.step = r.step;
  if (data_.header.fluid) {
    const double v = data_.header.grid.cellVolume();
    st.fluid.pressure.assign(r.pressure.begin(), r.pressure.end());
    st.fluid.pore_volume.resize(r.void_ratio.size());
    for (std::size_t c = 0; c < r.void_ratio.size(); ++c) {
      const double e = r.void_ratio[c];
      st.fluid.pore_volume[c] = std::isfinite(e) ? v * e / (1.0 + e) : v;  // an empty cell: all pore
    }
  }
  sim.control.phase = static_cast<Phase>(r.phase);
  sim.control.liquefied = r.liquefied != 0;
  sim.control.sigma_v0 = r.sigma_v0;
  sim.control.u0 = r.u0;

  // The status line's row: history.csv's at the record's time (its record's row).
  s.row = HistoryRow{};
  for (std::size_t k = 0; k < row_record_.size(); ++k) {
    if (row_record_[k] != index_) continue;
    const std::vector<double>& values = history_.rows[k];
    forEachColumn(s.row, [&](const char* name, auto& v) {
      const int c = history_.col(name);
      if (c >= 0) v = static_cast<std::remove_reference_t<decltype(v)>>(values[c]);
    });
    break;
  }
  s.row.time = r.time;
  s.probes = sampleProbes(sim, probes_);
  s.caption = phaseCaption(sim);
  s.done = index_ + 1 == count();
  s.steps_last_chunk = 0;
  s.steps_per_second = s.realtime_factor = 0.0;
  s.edit_log.clear();
  s.error.clear();
}

void ReplaySource::rebuildProbeSeries() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t rows = history_.rows.size();
  probe_u_.assign(probes_.size(), std::vector<double>(rows, nan));
  probe_e_.assign(probes_.size(), std::vector<double>(rows, nan));
  const core::CellGrid& g = data_.header.grid;
  for (std::size_t p = 0; p < probes_.size(); ++p) {
    const Cell& c = probes_[p];
    const int cu = history_.col("u_" + columnSuffix(c)), ce = history_.col("e_" + columnSuffix(c));
    const bool inside = data_.header.fluid && c.j >= 1 && c.k >= 1 && c.l >= 1 && c.j <= g.n.x() &&
                        c.k <= g.n.y() && c.l <= g.n.z();
    const int cell = inside ? g.index(c.j - 1, c.k - 1, c.l - 1) : -1;
    for (std::size_t k = 0; k < rows; ++k) {
      if (cu >= 0 && ce >= 0) {
        probe_u_[p][k] = history_.rows[k][cu];
        probe_e_[p][k] = history_.rows[k][ce];
      } else if (cell >= 0 && row_record_[k] < count()) {
        const ReplayRecord& r = data_.records[row_record_[k]];
        probe_u_[p][k] = r.pressure[cell];
        probe_e_[p][k] = r.void_ratio[cell];
      }
    }
  }
}

void ReplaySource::historyUpTo(GuiHistory& h) const {
  h = GuiHistory{};
  h.generation = 1;
  const int tcol = history_.col("time");
  if (tcol < 0) return;
  const double until = time(index_) + 0.5 * data_.header.dt;
  std::size_t rows = 0;
  while (rows < history_.rows.size() && history_.rows[rows][tcol] <= until) ++rows;
  const auto column = [&](const char* name, std::vector<double>& out) {
    const int c = history_.col(name);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.resize(rows);
    for (std::size_t k = 0; k < rows; ++k) out[k] = c >= 0 ? history_.rows[k][c] : nan;
  };
  column("time", h.time);
  column("shear_displacement", h.shear_displacement);
  column("shear_stress_base", h.shear_stress_base);
  column("p_eff", h.p_eff);
  column("sigma_v_eff", h.sigma_v_eff);
  column("u_mean", h.u_mean);
  column("r_u", h.r_u);
  column("void_ratio", h.void_ratio);
  for (std::size_t p = 0; p < probes_.size(); ++p) {
    h.probe_names.push_back(cellLabel(probes_[p]));
    h.probe_u.emplace_back(probe_u_[p].begin(), probe_u_[p].begin() + rows);
    h.probe_e.emplace_back(probe_e_[p].begin(), probe_e_[p].begin() + rows);
  }
}

}  // namespace qs::app
