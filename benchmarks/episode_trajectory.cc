#include "benchmarks/episode_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "benchmarks/number_format.h"
#include "core/atomic_file.h"

namespace unipoint {
namespace {

// Pitch and roll of R = Rz(yaw) Ry(pitch) Rx(roll) (rad).
double pitch_of(const Eigen::Matrix3d& R) { return std::asin(std::clamp(-R(2, 0), -1.0, 1.0)); }
double roll_of(const Eigen::Matrix3d& R) { return std::atan2(R(2, 1), R(2, 2)); }

}  // namespace

EpisodeObserver TrajectoryRecorder::observer() {
  rows_.clear();
  joint_names_.clear();
  foot_names_.clear();
  return [this](const EpisodeStepView& v) {
    const RobotState& s = v.env.state();
    const RobotAsset& robot = v.env.robot();
    if (joint_names_.empty()) {
      for (int dof : robot.driven_dofs) joint_names_.push_back(robot.model->dof_joint(dof).name);
      foot_names_ = robot.config.feet;
    }
    TrajectoryRow r;
    r.time_s = s.time_s;
    r.base_W = s.X_WB.translation();
    r.yaw_rad = s.yaw();
    const Eigen::Matrix3d R = s.X_WB.linear();
    r.pitch_rad = pitch_of(R);
    r.roll_rad = roll_of(R);
    r.velocity_W = s.v_WB_W;
    r.yaw_rate_radps = s.w_WB_W.z();
    r.command = v.env.command();
    r.joint_q_rad.resize(static_cast<Eigen::Index>(robot.driven_dofs.size()));
    for (std::size_t i = 0; i < robot.driven_dofs.size(); ++i)
      r.joint_q_rad(static_cast<Eigen::Index>(i)) = s.q(robot.driven_dofs[i]);
    r.joint_tau_nm = s.tau_driven;
    for (const FootState& foot : s.feet) {
      const Eigen::Vector3d sole = foot.X_WF.translation();
      Ray down;
      down.origin_W = (sole + Eigen::Vector3d(0, 0, kSoleClearanceRayLift_m)).cast<float>();
      down.dir_W = Eigen::Vector3f(0, 0, -1);
      const RayHit hit = v.env.terrain_scene().intersect(down);
      r.sole_W.push_back(sole);
      r.sole_clearance_m.push_back(hit.status == RayStatus::kHit
                                       ? static_cast<double>(hit.distance) - kSoleClearanceRayLift_m
                                       : std::numeric_limits<double>::quiet_NaN());
      r.foot_contact.push_back(foot.contact ? 1 : 0);
      r.contact_force_W.push_back(foot.contact_force_W);
      r.sole_pitch_rad.push_back(pitch_of(foot.X_WF.linear()));
      r.sole_roll_rad.push_back(roll_of(foot.X_WF.linear()));
    }
    rows_.push_back(r);
  };
}

std::string TrajectoryRecorder::csv() const {
  std::string out =
      "time_s,x_m,y_m,z_m,yaw_rad,pitch_rad,roll_rad,vx_mps,vy_mps,yaw_rate_radps,command_vx_mps,command_vy_mps,"
      "command_yaw_rate_radps";
  for (const std::string& name : joint_names_) out += ",q_" + name + "_rad";
  for (const std::string& name : joint_names_) out += ",tau_" + name + "_nm";
  for (const std::string& foot : foot_names_) {
    for (const char* column : {"_sole_x_m", "_sole_y_m", "_sole_z_m", "_clearance_m", "_contact",
                               "_force_x_n", "_force_y_n", "_force_z_n", "_pitch_rad", "_roll_rad"})
      out += "," + foot + column;
  }
  out += '\n';
  for (const TrajectoryRow& r : rows_) {
    const double values[] = {r.time_s,         r.base_W.x(),     r.base_W.y(),     r.base_W.z(),
                             r.yaw_rad,        r.pitch_rad,      r.roll_rad,       r.velocity_W.x(),
                             r.velocity_W.y(), r.yaw_rate_radps, r.command.x(),    r.command.y(),
                             r.command.z()};
    bool first = true;
    for (double x : values) {
      if (!first) out += ',';
      out += format_fixed(x, 6);
      first = false;
    }
    for (Eigen::Index j = 0; j < r.joint_q_rad.size(); ++j) out += ',' + format_fixed(r.joint_q_rad(j), 6);
    for (Eigen::Index j = 0; j < r.joint_tau_nm.size(); ++j) out += ',' + format_fixed(r.joint_tau_nm(j), 6);
    for (std::size_t f = 0; f < r.sole_W.size(); ++f) {
      for (int k = 0; k < 3; ++k) out += ',' + format_fixed(r.sole_W[f](k), 6);
      out += std::isnan(r.sole_clearance_m[f]) ? std::string(",nan") : ',' + format_fixed(r.sole_clearance_m[f], 6);
      out += r.foot_contact[f] ? ",1" : ",0";
      for (int k = 0; k < 3; ++k) out += ',' + format_fixed(r.contact_force_W[f](k), 6);
      out += ',' + format_fixed(r.sole_pitch_rad[f], 6) + ',' + format_fixed(r.sole_roll_rad[f], 6);
    }
    out += '\n';
  }
  return out;
}

void TrajectoryRecorder::write_csv(const std::filesystem::path& path) const {
  write_file_atomic(path, csv());
}

}  // namespace unipoint
