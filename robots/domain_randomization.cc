#include "robots/domain_randomization.h"

namespace unipoint {

RandomizationSample nominal_sample(int driven_joints, int bodies, double nominal_friction) {
  RandomizationSample s;
  s.kp_scale = Eigen::VectorXd::Ones(driven_joints);
  s.kd_scale = Eigen::VectorXd::Ones(driven_joints);
  s.motor_strength = Eigen::VectorXd::Ones(driven_joints);
  s.body_mass_scale = Eigen::VectorXd::Ones(bodies);
  s.friction = nominal_friction;
  return s;
}

RandomizationSample draw_randomization(const RandomizationRanges& r, int driven_joints, int bodies,
                                       RandomEngine& rng) {
  RandomizationSample s = nominal_sample(driven_joints, bodies);
  if (!r.enabled) return s;
  auto draw = [&](const Range& range) { return uniform(rng, range.lo, range.hi); };
  for (int i = 0; i < driven_joints; ++i) s.kp_scale[i] = draw(r.kp_scale);
  for (int i = 0; i < driven_joints; ++i) s.kd_scale[i] = draw(r.kd_scale);
  for (int i = 0; i < driven_joints; ++i) s.motor_strength[i] = draw(r.motor_strength);
  for (int b = 0; b < bodies; ++b) s.body_mass_scale[b] = draw(r.link_mass_scale);
  s.payload_kg = draw(r.payload_kg);
  for (int a = 0; a < 3; ++a)
    s.com_offset_B[a] = uniform(rng, -r.com_offset_max_B[a], r.com_offset_max_B[a]);
  s.friction = draw(r.friction);
  return s;
}

}  // namespace unipoint
