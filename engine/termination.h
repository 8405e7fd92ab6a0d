#pragma once
// When an episode ends, and why. The paper's rule: the base sinks below the least-squares plane
// of a ~1.7 x 1.1 m privileged scan (we read "below the plane minus a margin" as: the base height
// above that plane falls under `min_base_height_m`, 0.5 m for a base that stands at 0.885 m — a
// kneeling, sitting or fallen robot, or one that dropped into a pit), or illegal contact for
// ~1 s, or the time limit. A state that turns non-finite or an energy blow-up is a simulation
// fault: reported apart, never as the policy's success or failure.

#include "core/config_yaml.h"

namespace unipoint {

enum class Termination : int {
  kNone = 0,
  kFall,            // base too low over the terrain plane
  kIllegalContact,  // sustained contact of a forbidden body
  kTimeout,
  kGoal,            // crossed the goal line (evaluation ends the episode here)
  kSimFault,        // non-finite state or energy explosion
};
const char* to_string(Termination t);

struct TerminationParams {
  double min_base_height_m = 0.5;
  double illegal_contact_s = 1.0;
  double max_kinetic_energy_j = 1e5;  // ~50 m/s for a 75 kg robot: only a numerical blow-up
};
TerminationParams read_termination_params(const ConfigNode& node);

struct TerminationInputs {
  bool state_finite = true;
  double kinetic_energy_j = 0.0;
  double base_height_over_plane_m = 0.885;
  double illegal_contact_duration_s = 0.0;  // continuous time with illegal contact
  double time_s = 0.0;
  double time_limit_s = 20.0;
  bool crossed_goal = false;
  bool end_at_goal = false;
};

// First matching reason in order: sim fault, fall, illegal contact, goal, timeout.
Termination check_termination(const TerminationParams& params, const TerminationInputs& in);

}  // namespace unipoint
