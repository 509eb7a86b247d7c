// The window's keys (the table in gui_help.cpp): each turns into a Controls request, a view
// change or a window action. Keys typed into a text field are left to that field.
#pragma once

#include "app/gui/state.h"
#include "app/gui/sim_thread.h"

namespace qs::app {

void handleKeys(GuiState& g, SnapshotSource& sim);

// The next colour-by quantity after c in the quantity table (wrapping), and the next cell view.
Quantity nextQuantity(Quantity c);
render::CellView nextCellView(render::CellView v);

}  // namespace qs::app
