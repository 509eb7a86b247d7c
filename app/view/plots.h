// The time-history plots each procedure shows: one table of panels (title, axes with units, the
// history columns of its curves and their display scale), read by the film frames (app/headless)
// and sharing its curve colours with the window's plot panel, so that a curve is labelled,
// scaled and coloured alike wherever it is drawn.
//
// Cyclic torsion shows the seed's Fig. 8: (a) the loading plate's shear displacement, (b) the
// shear stress at the base, (c) the excess pore pressure (specimen mean and probe cells) against
// time and (d) the stress path, tau against p'. Sand boiling shows Fig. 10's histories: the
// excess pore pressure and void ratio of the probe cells (the injection cell and those above
// it), the strip's rise and the water injected. Seepage and the oedometer show their own.
#pragma once

#include <string>
#include <vector>

#include "app/sim/history.h"
#include "app/sim/scenario.h"
#include "render/chart.h"
#include "render/colormap.h"

namespace qs::app {

// Where a curve's values come from: a column of the history row, or a probe cell's excess pore
// pressure (Pa) or void ratio (-).
struct HistorySource {
  double HistoryRow::*column = &HistoryRow::time;  // null: a probe's value
  int probe = -1;                                  // index into HistoryRow::probe_u / probe_e
  bool probe_void_ratio = false;
  double value(const HistoryRow& row) const;       // NaN where the row lacks the probe
};

struct PanelCurve {
  std::string label;  // legend entry, e.g. "cell (3,3,2), injection"
  HistorySource y;
  int color = 0;      // index into plotColor
};

struct PlotPanel {
  // Title, axis labels with units, display scales (SI value * scale = the unit the label names),
  // zero line and range rules.
  render::ChartSpec spec;
  HistorySource x;      // time unless a stress path
  std::vector<PanelCurve> curves;
};

// The four panels of the scenario's procedure; `probe_names` are the history's ("j_k_l").
std::vector<PlotPanel> plotPanels(const Scenario& scenario, const std::vector<std::string>& probe_names);

// The curve colours, in order (white first, for the specimen's mean).
render::Color plotColor(int index);

}  // namespace qs::app
