// The rule for a hidden dash pattern where a stroke switches between seen
// and hidden (draw/dash_switch.h), on a pattern of 10 on, 5 off.
#include <gtest/gtest.h>

#include "draw/dash_switch.h"

namespace geofig::draw {
namespace {

const std::vector<double> kDash{10, 5};

TEST(DashSwitchRule, AWholeRunAwayFromSwitchesIsLeftAsItIs) {
  const CleanDashedRun c = clean_dash_switches({3, 47}, kDash, false, false);
  EXPECT_DOUBLE_EQ(c.dashed.from, 3);
  EXPECT_DOUBLE_EQ(c.dashed.to, 47);
  EXPECT_TRUE(c.solid.empty());
}

TEST(DashSwitchRule, ADashLessThanHalfHiddenAtASwitchIsLeftOut) {
  // Starts at 8 in the dash [0, 10]: 2 of it hidden, left out; the run's pattern begins at 10.
  const CleanDashedRun c = clean_dash_switches({8, 40}, kDash, true, false);
  EXPECT_DOUBLE_EQ(c.dashed.from, 10);
  EXPECT_TRUE(c.solid.empty());
  // Ends at 32 in the dash [30, 40]: 2 of it hidden, left out.
  EXPECT_DOUBLE_EQ(clean_dash_switches({0, 32}, kDash, false, true).dashed.to, 30);
}

TEST(DashSwitchRule, ADashHalfHiddenOrMoreIsKept) {
  const CleanDashedRun c = clean_dash_switches({4, 36}, kDash, true, true);
  EXPECT_DOUBLE_EQ(c.dashed.from, 4);
  EXPECT_DOUBLE_EQ(c.dashed.to, 36);
  EXPECT_TRUE(c.solid.empty());
}

TEST(DashSwitchRule, AGapLessThanHalfHiddenAtASwitchIsInked) {
  // Starts at 14 in the gap [10, 15]: 1 of it hidden, drawn solid up to the next dash.
  const CleanDashedRun c = clean_dash_switches({14, 40}, kDash, true, false);
  ASSERT_EQ(c.solid.size(), 1u);
  EXPECT_DOUBLE_EQ(c.solid[0].from, 14);
  EXPECT_DOUBLE_EQ(c.solid[0].to, 15);
  // Ends at 41 in the gap [40, 45]: 1 of it hidden, inked.
  const CleanDashedRun e = clean_dash_switches({0, 41}, kDash, false, true);
  ASSERT_EQ(e.solid.size(), 1u);
  EXPECT_DOUBLE_EQ(e.solid[0].from, 40);
  EXPECT_DOUBLE_EQ(e.solid[0].to, 41);
}

TEST(DashSwitchRule, APathsOwnEndIsNoSwitch) {
  const CleanDashedRun c = clean_dash_switches({8, 32}, kDash, false, false);
  EXPECT_DOUBLE_EQ(c.dashed.from, 8);
  EXPECT_DOUBLE_EQ(c.dashed.to, 32);
}

TEST(DashSwitchRule, ARunInsideOneDashOrGapIsGap) {
  // Behind a thin edge: inside the dash [15, 25], or inside the gap [25, 30].
  EXPECT_TRUE(clean_dash_switches({16, 24}, kDash, true, true).dashed.empty());
  const CleanDashedRun g = clean_dash_switches({26, 29}, kDash, true, true);
  EXPECT_TRUE(g.solid.empty());
  // Where only one end is a switch, the half-hidden rule holds.
  EXPECT_FALSE(clean_dash_switches({16, 24}, kDash, true, false).dashed.empty());
}

}  // namespace
}  // namespace geofig::draw
