// The time loop's guard against a collapsed step (solve/step_collapse.hpp).
#include <gtest/gtest.h>

#include <limits>

#include "solve/step_collapse.hpp"

using namespace crater;

// The steps of the 0.067 mm aluminium sphere with the paper's expansion (2.6e-9 s falling to
// 3.4e-12 s and back) pass; a fall to below 1e-4 of the largest step stops the run, however
// the step got there, and the largest is the segment's, not the last one's.
TEST(StepCollapse, StopsARunawayNotACompression) {
  StepCollapse g;
  for (double dt : {2.6e-9, 1.5e-10, 8.5e-11, 1.9e-11, 3.4e-12, 8.0e-11, 2.0e-9}) EXPECT_FALSE(g.collapsed(dt)) << dt;
  EXPECT_DOUBLE_EQ(g.largest(), 2.6e-9);
  EXPECT_FALSE(g.collapsed(2.61e-13));
  EXPECT_TRUE(g.collapsed(2.59e-13));
  EXPECT_TRUE(g.collapsed(1e-94));
  // An unbounded step (no signal anywhere) records nothing; a first step is never collapsed.
  StepCollapse h;
  EXPECT_FALSE(h.collapsed(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(h.collapsed(1e-30));
  EXPECT_TRUE(h.collapsed(1e-35));
}
