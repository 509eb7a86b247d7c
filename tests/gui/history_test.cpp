// The window's plots (gui_history.h): samples append in time order, one at the last sample's
// time is dropped, and when the clock goes back (the test begins from the specimen the window
// packed, its clock from zero) the plots restart with the test, as history.csv does.
#include "app/gui/history.h"

#include <gtest/gtest.h>

namespace qs::app {
namespace {

Snapshot sampleAt(double t, double u) {
  Snapshot s;
  s.generation = 1;
  s.row.time = t;
  s.row.u_mean = u;
  return s;
}

TEST(GuiHistory, TheTestsClockRestartsThePlots) {
  GuiHistory h;
  // Packing: 0 .. 0.30 s.
  for (int k = 0; k <= 30; ++k) appendSample(h, sampleAt(0.01 * k, 0.0));
  ASSERT_EQ(h.time.size(), 31u);
  appendSample(h, sampleAt(0.30, 0.0));  // the same moment again (paused): dropped
  EXPECT_EQ(h.time.size(), 31u);
  // The test, from 0 on its own clock: every sample is kept, the packing's are gone.
  for (int k = 0; k <= 12; ++k) appendSample(h, sampleAt(0.01 * k, 1000.0 * k));
  ASSERT_EQ(h.time.size(), 13u);
  EXPECT_DOUBLE_EQ(h.time.front(), 0.0);
  EXPECT_DOUBLE_EQ(h.time.back(), 0.12);
  EXPECT_DOUBLE_EQ(h.u_mean.back(), 12000.0);
}

}  // namespace
}  // namespace qs::app
