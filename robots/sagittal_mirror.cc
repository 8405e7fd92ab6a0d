#include "robots/sagittal_mirror.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace unipoint {
namespace {

bool replace_once(std::string* s, const std::string& from, const std::string& to, bool at_start) {
  const std::size_t at = at_start ? (s->rfind(from, 0) == 0 ? 0 : std::string::npos) : s->find(from);
  if (at == std::string::npos) return false;
  s->replace(at, from.size(), to);
  return true;
}

// A pseudovector (an axis or an angular velocity) reflected in the x-z plane.
Eigen::Vector3d mirror_axial(const Eigen::Vector3d& a) { return {-a.x(), a.y(), -a.z()}; }
// A position or a velocity reflected in the x-z plane.
Eigen::Vector3d mirror_polar(const Eigen::Vector3d& p) { return {p.x(), -p.y(), p.z()}; }

bool near(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(a)); }

}  // namespace

std::string mirror_joint_name(const std::string& name) {
  std::string s = name;
  if (replace_once(&s, "left_", "right_", true) || replace_once(&s, "right_", "left_", true) ||
      replace_once(&s, "_left_", "_right_", false) || replace_once(&s, "_right_", "_left_", false))
    return s;
  return name;
}

JointMirror sagittal_mirror(const RobotAsset& asset) {
  const RobotModel& model = *asset.model;
  const int na = asset.num_actions();
  const std::string where = asset.config.urdf.string();
  auto fail = [&](const std::string& joint, const std::string& what) {
    throw std::runtime_error(where + ": joint '" + joint + "' has no mirror image (" + what +
                             "): the robot is not left-right symmetric, so the symmetry loss "
                             "cannot be used with it");
  };
  // joint frames in the base frame at q = 0 (the default stance is checked separately)
  const std::vector<Eigen::Isometry3d> X_B =
      model.forward_kinematics(Eigen::VectorXd::Zero(model.num_dofs()), Eigen::Isometry3d::Identity());
  JointMirror m;
  m.partner.resize(static_cast<std::size_t>(na));
  m.sign.resize(static_cast<std::size_t>(na));
  for (int i = 0; i < na; ++i) m.names.push_back(model.dof_joint(asset.driven_dofs[static_cast<std::size_t>(i)]).name);
  for (int i = 0; i < na; ++i) {
    const std::string& name = m.names[static_cast<std::size_t>(i)];
    const std::string partner_name = mirror_joint_name(name);
    int p = -1;
    for (int j = 0; j < na; ++j)
      if (m.names[static_cast<std::size_t>(j)] == partner_name) p = j;
    if (p < 0) fail(name, "'" + partner_name + "' is not a driven joint");
    const int dof_i = asset.driven_dofs[static_cast<std::size_t>(i)];
    const int dof_p = asset.driven_dofs[static_cast<std::size_t>(p)];
    const BodyInfo& body_i = model.bodies()[static_cast<std::size_t>(dof_i + 1)];
    const BodyInfo& body_p = model.bodies()[static_cast<std::size_t>(dof_p + 1)];
    const Eigen::Isometry3d& Xi = X_B[static_cast<std::size_t>(dof_i + 1)];
    const Eigen::Isometry3d& Xp = X_B[static_cast<std::size_t>(dof_p + 1)];
    const Eigen::Vector3d axis_i = Xi.linear() * body_i.axis_J;
    const Eigen::Vector3d axis_p = Xp.linear() * body_p.axis_J;
    const double s = axis_p.dot(mirror_axial(axis_i));
    if (!near(std::abs(s), 1.0)) {
      std::ostringstream os;
      os << "its axis in the base frame is (" << axis_i.transpose() << "), '" << partner_name
         << "''s is (" << axis_p.transpose() << "), not +-(" << mirror_axial(axis_i).transpose() << ")";
      fail(name, os.str());
    }
    if ((mirror_polar(Xi.translation()) - Xp.translation()).norm() > 1e-6)
      fail(name, "its origin is not the mirror image of '" + partner_name + "''s");
    if (!near(body_i.mass, body_p.mass)) fail(name, "its link's mass differs from '" + partner_name + "''s");
    const float sign = s > 0 ? 1.0f : -1.0f;
    const JointInfo& ji = model.dof_joint(dof_i);
    const JointInfo& jp = model.dof_joint(dof_p);
    // the partner's range is the mirror image of this joint's: [lo, hi] or [-hi, -lo]
    const double lo = sign > 0 ? ji.lower : -ji.upper, hi = sign > 0 ? ji.upper : -ji.lower;
    if (!near(lo, jp.lower) || !near(hi, jp.upper)) fail(name, "its limits do not mirror '" + partner_name + "''s");
    if (!near(sign * asset.default_action_q[i], asset.default_action_q[p]))
      fail(name, "its default angle does not mirror '" + partner_name + "''s");
    const PdActuatorSet& a = asset.actuators;
    const TorqueSpeedCurve& ci = a.curves[static_cast<std::size_t>(i)];
    const TorqueSpeedCurve& cp = a.curves[static_cast<std::size_t>(p)];
    if (!near(a.kp[i], a.kp[p]) || !near(a.kd[i], a.kd[p]) || !near(ci.peak_torque, cp.peak_torque) ||
        !near(ci.knee_speed, cp.knee_speed) || !near(ci.max_speed, cp.max_speed))
      fail(name, "its gains or torque envelope differ from '" + partner_name + "''s");
    m.partner[static_cast<std::size_t>(i)] = p;
    m.sign[static_cast<std::size_t>(i)] = sign;
  }
  return m;
}

}  // namespace unipoint
