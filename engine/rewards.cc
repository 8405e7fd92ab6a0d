#include "engine/rewards.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <regex>

#include "sensors/height_scan.h"

namespace unipoint {
namespace {

constexpr std::array<std::string_view, kNumRewardTerms> kNames = {
    "lin_vel_xy",      "lin_vel_z",        "yaw_rate",     "foot_sole_scan",   "base_orientation",
    "base_height",     "actuator_effort",  "joint_velocity", "action_rate",    "action_smooth",
    "limit_violations", "foot_slip",       "foot_impact",  "illegal_contact",  "feet_air_time",
    "gait_contact",    "gait_joint_reference", "joint_deviation", "feet_stumble",
    "sole_flush"};

double positive(double x) { return x > 0.0 ? x : 0.0; }

}  // namespace

std::string_view reward_term_name(RewardTerm term) { return kNames[static_cast<int>(term)]; }

RewardParams read_reward_params(const ConfigNode& node) {
  RewardParams p;
  MapReader r(node);
  if (auto w = r.child("weights")) {
    MapReader wr(*w);
    for (int i = 0; i < kNumRewardTerms; ++i) wr.read(kNames[static_cast<std::size_t>(i)], &p.weight[static_cast<std::size_t>(i)]);
    wr.finish();
  }
  r.read("sigma_v_mps", &p.sigma_v_mps);
  r.read("sigma_w_radps", &p.sigma_w_radps);
  r.read("yaw_rate_window_s", &p.yaw_rate_window_s);
  r.read("sigma_g", &p.sigma_g);
  r.read("sigma_h_m", &p.sigma_h_m);
  r.read("base_height_target_m", &p.base_height_target_m);
  r.read("effort_coef", &p.effort_coef);
  r.read("joint_velocity_coef", &p.joint_velocity_coef);
  r.read("sole_band_low_m", &p.sole_band_low_m);
  r.read("sole_band_high_m", &p.sole_band_high_m);
  r.read("sole_doubling", &p.sole_doubling);
  r.read("impact_threshold_mps2", &p.impact_threshold_mps2);
  r.read("feet_air_time_cap_s", &p.feet_air_time_cap_s);
  r.read("feet_air_time_min_command_mps", &p.feet_air_time_min_command_mps);
  r.read("gait_stance_fraction", &p.gait_stance_fraction);
  r.read("gait_min_command_mps", &p.gait_min_command_mps);
  r.read("gait_knee_amplitude_rad", &p.gait_knee_amplitude_rad);
  r.read("gait_ramp_s", &p.gait_ramp_s);
  r.read("stumble_force_ratio", &p.stumble_force_ratio);
  r.read("sole_flush_tolerance_m", &p.sole_flush_tolerance_m);
  if (auto joints = r.child("joint_deviation_joints")) {
    if (joints->is_map()) {
      for (const std::string& pattern : joints->keys()) {
        const double scale = joints->find(pattern)->as<double>();
        if (!(scale >= 0 && std::isfinite(scale)))
          joints->fail_key(pattern, "expected a scale >= 0 for the joints of this pattern");
        p.joint_deviation_joints.push_back(pattern);
        p.joint_deviation_scales.push_back(scale);
      }
    } else if (joints->is_sequence()) {
      p.joint_deviation_joints = joints->as<std::vector<std::string>>();
      p.joint_deviation_scales.assign(p.joint_deviation_joints.size(), 1.0);
    } else if (!joints->is_null()) {
      joints->fail("expected a list of joint-name patterns or a map from pattern to scale");
    }
  }
  r.read("slope_aligned_velocity", &p.slope_aligned_velocity);
  r.read("foot_sole_scan", &p.foot_sole_scan);
  r.read("only_positive_total", &p.only_positive_total);
  r.read("total_scale", &p.total_scale);
  r.finish();
  if (!(p.total_scale > 0 && std::isfinite(p.total_scale))) {
    node.fail("expected rewards.total_scale to be a positive finite factor");
  }
  for (double s : {p.sigma_v_mps, p.sigma_w_radps, p.sigma_g, p.sigma_h_m}) {
    if (!(s > 0)) node.fail("reward bandwidths (sigma_*) must be positive");
  }
  if (!(p.yaw_rate_window_s >= 0 && std::isfinite(p.yaw_rate_window_s)))
    node.fail_key("yaw_rate_window_s", "expected a window >= 0 s (0: each step's own yaw rate)");
  if (!(p.stumble_force_ratio > 0 && std::isfinite(p.stumble_force_ratio)))
    node.fail_key("stumble_force_ratio", "expected a positive ratio of horizontal to vertical contact force");
  if (!(p.sole_flush_tolerance_m > 0 && p.sole_flush_tolerance_m < SoleScanConfig{}.start_above_m))
    node.fail_key("sole_flush_tolerance_m", "expected a tolerance in (0, 0.10) m, under the sole scan's start above the sole");
  if (!(p.feet_air_time_cap_s > 0)) node.fail_key("feet_air_time_cap_s", "expected a positive cap (s)");
  if (!(p.gait_stance_fraction >= 0.5 && p.gait_stance_fraction < 1.0))
    node.fail_key("gait_stance_fraction", "expected a fraction of the period in [0.5, 1)");
  if (!(p.gait_ramp_s >= 0 && std::isfinite(p.gait_ramp_s)))
    node.fail_key("gait_ramp_s", "expected a ramp >= 0 s (0: the gait terms in full from the first step)");
  for (const std::string& pattern : p.joint_deviation_joints) {
    try {
      (void)std::regex(pattern, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      node.fail_key("joint_deviation_joints", "'" + pattern + "' is not a regular expression (" + e.what() + ")");
    }
  }
  if (p.weight[static_cast<std::size_t>(RewardTerm::kJointDeviation)] != 0.0 && p.joint_deviation_joints.empty())
    node.fail_key("joint_deviation_joints",
                  "expected the joints (regular expressions) that weights.joint_deviation penalises");
  if (!(p.sole_band_low_m < p.sole_band_high_m)) {
    node.fail("expected sole_band_low_m < sole_band_high_m");
  }
  return p;
}

bool reads_sole_scan(const RewardParams& p) {
  return p.foot_sole_scan || p.weight[static_cast<std::size_t>(RewardTerm::kSoleFlush)] != 0.0;
}

double sole_violation_fraction(const std::vector<double>& d, double low, double high) {
  if (d.empty()) return 0.0;
  int bad = 0;
  for (double x : d) bad += !(x >= low && x <= high);  // NaN (no hit) fails both comparisons
  return static_cast<double>(bad) / static_cast<double>(d.size());
}

namespace {
// Over the feet in stance, the sum of their soles' fractions of rays outside [low, high]: the
// paper's sole term and sole_flush, with their own bands.
double stance_sole_violations(const std::vector<FootRewardInputs>& feet, double low_m, double high_m) {
  double sum = 0.0;
  for (const auto& f : feet) {
    if (f.stance) sum += sole_violation_fraction(f.sole_deviation_m, low_m, high_m);
  }
  return sum;
}

// Leg `leg`'s own phase in [0, 1): the right leg runs half a period behind the left.
double leg_phase(int leg, double phase) {
  const double shifted = phase + 0.5 * leg;
  return shifted - std::floor(shifted);
}
}  // namespace

bool gait_stance_scheduled(const RewardParams& p, int foot, double phase, double command_speed_mps) {
  if (command_speed_mps <= p.gait_min_command_mps) return true;
  return leg_phase(foot, phase) < p.gait_stance_fraction;
}

Eigen::Vector3d gait_swing_reference(const RewardParams& p, int leg, double phase, double command_speed_mps) {
  if (gait_stance_scheduled(p, leg, phase, command_speed_mps)) return Eigen::Vector3d::Zero();
  const double progress = (leg_phase(leg, phase) - p.gait_stance_fraction) / (1.0 - p.gait_stance_fraction);
  const double knee = p.gait_knee_amplitude_rad * std::sin(M_PI * progress);
  // thigh forward by knee/2 and the shank back by knee/2 from it: the ankle's -knee/2 levels the sole
  return Eigen::Vector3d(-0.5 * knee, knee, -0.5 * knee);
}

RewardBreakdown compute_rewards(const RewardParams& p, const RewardInputs& in) {
  RewardBreakdown out;
  auto& t = out.term;
  const auto set = [&](RewardTerm k, double v) { t[static_cast<std::size_t>(k)] = v; };

  // tracking, against the (slope-aligned) command velocity
  const Eigen::Vector3d e = in.base_velocity_W - in.command_velocity_W;
  const double sv2 = p.sigma_v_mps * p.sigma_v_mps;
  set(RewardTerm::kLinVelXY, std::exp(-e.head<2>().squaredNorm() / sv2));
  set(RewardTerm::kLinVelZ, std::exp(-e.z() * e.z() / sv2));
  const double ew = in.base_yaw_rate_radps - in.command_yaw_rate_radps;
  set(RewardTerm::kYawRate, std::exp(-ew * ew / (p.sigma_w_radps * p.sigma_w_radps)));

  // foot-sole support integrity on stance feet; the paper's form carries the minus sign
  double sole = 0.0;
  if (p.foot_sole_scan) {
    sole = stance_sole_violations(in.feet, p.sole_band_low_m, p.sole_band_high_m);
    if (in.sole_doubled) sole *= p.sole_doubling;
  }
  set(RewardTerm::kFootSoleScan, -sole);

  // posture and height
  const Eigen::Vector3d g_err = in.gravity_B - Eigen::Vector3d(0, 0, -1);
  set(RewardTerm::kBaseOrientation, 1.0 - std::exp(-g_err.squaredNorm() / (p.sigma_g * p.sigma_g)));
  const double low = positive(p.base_height_target_m - in.base_height_m);
  set(RewardTerm::kBaseHeight, 1.0 - std::exp(-low * low / (p.sigma_h_m * p.sigma_h_m)));

  // actuators
  set(RewardTerm::kActuatorEffort, -p.effort_coef * in.torque_normalized.squaredNorm());
  set(RewardTerm::kJointVelocity, -p.joint_velocity_coef * in.velocity_normalized.squaredNorm());
  if (in.action.size() > 0 && in.prev_action.size() == in.action.size()) {
    set(RewardTerm::kActionRate, (in.action - in.prev_action).squaredNorm());
    if (in.prev_prev_action.size() == in.action.size()) {
      set(RewardTerm::kActionSmooth,
          (in.action - 2.0 * in.prev_action + in.prev_prev_action).squaredNorm());
    }
  }
  set(RewardTerm::kLimitViolations, in.limit_violations);

  // stance feet
  const double v_co = std::max(in.command_speed_mps, 1.0);
  double slip = 0.0, impact = 0.0;
  for (const auto& f : in.feet) {
    if (!f.stance) continue;
    slip += f.velocity_W.squaredNorm() / (v_co * v_co);
    impact += positive(f.acceleration_mps2 - p.impact_threshold_mps2);
  }
  set(RewardTerm::kFootSlip, slip);
  set(RewardTerm::kFootImpact, impact);
  set(RewardTerm::kIllegalContact, in.illegal_contact_bodies);

  // single stance held: the shorter of the stance foot's contact time and the swing foot's air
  // time (with more than two feet: the shortest time in mode of any foot), capped
  int on_ground = 0;
  double in_mode_min_s = std::numeric_limits<double>::infinity();
  for (const auto& f : in.feet) {
    on_ground += f.stance;
    in_mode_min_s = std::min(in_mode_min_s, f.stance ? f.contact_time_s : f.air_time_s);
  }
  const bool single_stance = on_ground == 1 && in.feet.size() >= 2;
  const bool moving_command = in.command_speed_mps > p.feet_air_time_min_command_mps;
  set(RewardTerm::kFeetAirTime,
      single_stance && moving_command ? std::min(in_mode_min_s, p.feet_air_time_cap_s) : 0.0);

  // the two feet against the clock's schedule
  double matching = 0.0;
  const int scheduled_feet = static_cast<int>(std::min<std::size_t>(in.feet.size(), 2));
  for (int f = 0; f < scheduled_feet; ++f)
    matching += in.feet[static_cast<std::size_t>(f)].stance ==
                gait_stance_scheduled(p, f, in.gait_phase, in.command_speed_mps);
  set(RewardTerm::kGaitContact, scheduled_feet > 0 ? matching / scheduled_feet : 0.0);
  if (in.leg_pitch_q_rel.size() == 6) {
    double error2 = 0.0;
    for (int leg = 0; leg < 2; ++leg)
      error2 += (in.leg_pitch_q_rel.segment<3>(3 * leg) -
                 gait_swing_reference(p, leg, in.gait_phase, in.command_speed_mps)).squaredNorm();
    set(RewardTerm::kGaitJointReference, std::exp(-2.0 * std::sqrt(error2)));
  }
  set(RewardTerm::kJointDeviation, in.deviation_q_rel.cwiseAbs().sum());  // 0 when empty
  bool stumbling = false;
  for (const auto& f : in.feet)
    stumbling |= f.contact_force_W.head<2>().norm() > p.stumble_force_ratio * std::abs(f.contact_force_W.z());
  set(RewardTerm::kFeetStumble, stumbling ? 1.0 : 0.0);
  set(RewardTerm::kSoleFlush, stance_sole_violations(in.feet, -p.sole_flush_tolerance_m, p.sole_flush_tolerance_m));
  if (p.gait_ramp_s > 0) {
    const double ramp = std::min(1.0, in.episode_time_s / p.gait_ramp_s);
    t[static_cast<std::size_t>(RewardTerm::kGaitContact)] *= ramp;
    t[static_cast<std::size_t>(RewardTerm::kGaitJointReference)] *= ramp;
  }

  for (int i = 0; i < kNumRewardTerms; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.weighted[k] = p.weight[k] * t[k];
    out.total += out.weighted[k];
  }
  // the weighted terms stay as they are (logs show them); only the sum the learner sees is clipped
  if (p.only_positive_total) out.total = std::max(0.0, out.total);
  out.total *= p.total_scale;
  return out;
}

}  // namespace unipoint
