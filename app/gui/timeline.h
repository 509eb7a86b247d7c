// The replay's timeline (`quicksand gui DIR`): a slider over the records with first / back /
// play-pause / on / last buttons and the speed in records per frame, drawn in the control
// panel in place of the live simulation's controls; the keys that move along it (Left one
// record back, Home the first, End the last; Space, Right, +/- and Backspace as in the live
// window, through the Controls); and what a newly taken record sets in the window's state.
#pragma once

#include "app/gui/replay_source.h"
#include "app/gui/state.h"

namespace qs::app {

void drawTimeline(GuiState& g, ReplaySource& replay);
void handleTimelineKeys(ReplaySource& replay);
// After a snapshot of `replay` was taken into g.snap: the plots up to its time and the
// displacement reference of the records (the test's start).
void showRecord(GuiState& g, const ReplaySource& replay);

}  // namespace qs::app
