// The window's own time histories, one sample per published snapshot (so the plots move at every
// speed), kept on the render thread. They restart when the simulation is rebuilt (the snapshot's
// generation changes) or its clock goes back (the test begins after the window packed the
// specimen), and halve their resolution when full, so memory stays bounded over a long
// session while the whole run stays visible.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/gui/sim_thread.h"

namespace qs::app {

struct GuiHistory {
  std::uint64_t generation = ~std::uint64_t{0};
  std::vector<double> time;               // s
  std::vector<double> shear_displacement; // m
  std::vector<double> shear_stress_base;  // Pa
  std::vector<double> p_eff;              // Pa
  std::vector<double> sigma_v_eff;        // Pa
  std::vector<double> u_mean;             // Pa
  std::vector<double> r_u;                // -
  std::vector<double> void_ratio;         // -
  std::vector<std::string> probe_names;   // "(j,k,l)"
  std::vector<std::vector<double>> probe_u;  // Pa, per probe
  std::vector<std::vector<double>> probe_e;  // -, per probe
};

inline constexpr std::size_t kGuiHistoryCapacity = 8192;

// Appends the snapshot's sample (restarting on a new generation or an earlier time, keeping the
// probes' past when the probe list changes; a sample at the last one's time is ignored).
void appendSample(GuiHistory& h, const Snapshot& s);

}  // namespace qs::app
