#include "engine/termination.h"

#include <cmath>

namespace unipoint {

const char* to_string(Termination t) {
  switch (t) {
    case Termination::kNone: return "none";
    case Termination::kFall: return "fall";
    case Termination::kIllegalContact: return "illegal_contact";
    case Termination::kTimeout: return "timeout";
    case Termination::kGoal: return "goal";
    case Termination::kSimFault: return "sim_fault";
  }
  return "unknown";
}

TerminationParams read_termination_params(const ConfigNode& node) {
  TerminationParams p;
  MapReader r(node);
  r.read("min_base_height_m", &p.min_base_height_m);
  r.read("illegal_contact_s", &p.illegal_contact_s);
  r.read("max_kinetic_energy_j", &p.max_kinetic_energy_j);
  r.finish();
  if (!(p.min_base_height_m > 0 && p.illegal_contact_s > 0 && p.max_kinetic_energy_j > 0)) {
    node.fail("termination thresholds must be positive");
  }
  return p;
}

Termination check_termination(const TerminationParams& p, const TerminationInputs& in) {
  if (!in.state_finite || !std::isfinite(in.kinetic_energy_j) ||
      in.kinetic_energy_j > p.max_kinetic_energy_j) {
    return Termination::kSimFault;
  }
  if (in.base_height_over_plane_m < p.min_base_height_m) return Termination::kFall;
  // durations are sums of control periods (50 x 0.02 s); allow their rounding
  if (in.illegal_contact_duration_s >= p.illegal_contact_s - 1e-9) return Termination::kIllegalContact;
  if (in.end_at_goal && in.crossed_goal) return Termination::kGoal;
  if (in.time_s >= in.time_limit_s) return Termination::kTimeout;
  return Termination::kNone;
}

}  // namespace unipoint
