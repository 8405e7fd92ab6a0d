#include "engine/termination.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unipoint {
namespace {

TEST(Termination, NormalStanceRunsOn) {
  EXPECT_EQ(check_termination({}, TerminationInputs{}), Termination::kNone);
}

TEST(Termination, ScriptedFallFiresBelowThePlaneMargin) {
  TerminationInputs in;
  // a base sinking from standing height: fires exactly when it passes 0.5 m above the plane
  for (double h = 0.885; h > 0.2; h -= 0.01) {
    in.base_height_over_plane_m = h;
    const Termination t = check_termination({}, in);
    EXPECT_EQ(t, h < 0.5 ? Termination::kFall : Termination::kNone) << h;
  }
}

TEST(Termination, SustainedIllegalContactAfterOneSecond) {
  TerminationInputs in;
  double duration = 0.0;
  int fired_at = -1;
  for (int step = 1; step <= 60 && fired_at < 0; ++step) {
    duration += 0.02;  // contact every 50 Hz control step
    in.illegal_contact_duration_s = duration;
    if (check_termination({}, in) == Termination::kIllegalContact) fired_at = step;
  }
  EXPECT_EQ(fired_at, 50);
}

TEST(Termination, FaultsGoalAndTimeout) {
  TerminationInputs in;
  in.state_finite = false;
  in.base_height_over_plane_m = 0.1;
  EXPECT_EQ(check_termination({}, in), Termination::kSimFault) << "a fault outranks a fall";
  in = {};
  in.kinetic_energy_j = 2e5;
  EXPECT_EQ(check_termination({}, in), Termination::kSimFault);
  in = {};
  in.kinetic_energy_j = std::nan("");
  EXPECT_EQ(check_termination({}, in), Termination::kSimFault);
  in = {};
  in.crossed_goal = true;
  EXPECT_EQ(check_termination({}, in), Termination::kNone) << "training runs past the goal";
  in.end_at_goal = true;
  EXPECT_EQ(check_termination({}, in), Termination::kGoal);
  in = {};
  in.time_s = 20.0;
  EXPECT_EQ(check_termination({}, in), Termination::kTimeout);
}

}  // namespace
}  // namespace unipoint
