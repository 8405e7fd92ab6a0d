#pragma once
// The immutable description of a robot, read from a URDF (urdfdom) with its meshes (assimp), and
// checked: every bad input is a std::runtime_error naming the file and the element.
//
// Two views of the same robot:
//  - links/joints: the URDF as written (every link, every joint with its kind);
//  - bodies: the rigid bodies of the simulation. A body is one link that moves (the root, or the
//    child of a revolute/continuous joint) together with every link fixed to it, their masses,
//    inertias and colliders merged into the moving link's frame. Body 0 is the root; body i > 0
//    is driven by degree of freedom i - 1, and a body's parent always has a smaller index.
// Every URDF link is also a frame on its body (sensor mounts are massless fixed links).
// Nothing here is specific to one robot.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "robots/mesh_loader.h"

namespace unipoint {

// A collision or visual geometry of a link.
struct Shape {
  enum class Kind { kBox, kSphere, kCylinder, kMesh };
  Kind kind = Kind::kBox;
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  // shape pose in its link (or body) frame
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();       // full extents (box)
  double radius = 0;                                        // sphere, cylinder
  double length = 0;                                        // cylinder, along the shape's z
  std::shared_ptr<const TriangleMesh> mesh;                 // mesh (collision: its convex hull)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  std::filesystem::path mesh_file;                          // resolved file of a mesh
};

// One URDF link as written.
struct LinkInfo {
  std::string name;
  bool has_inertial = false;
  double mass = 0;                                      // kg
  Eigen::Vector3d com_L = Eigen::Vector3d::Zero();      // centre of mass in the link frame
  Eigen::Matrix3d I_com_L = Eigen::Matrix3d::Zero();    // inertia about the CoM, link axes
  std::vector<Shape> collisions;
  std::vector<Shape> visuals;
  int parent_joint = -1;                                // -1 for the root
  int body = -1;                                        // the body this link is part of
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();  // link frame in its body frame
};

// One URDF joint as written.
struct JointInfo {
  enum class Kind { kRevolute, kContinuous, kFixed };
  std::string name;
  Kind kind = Kind::kFixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint (= child link) frame at q = 0,
                                                           // in the parent link frame
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();       // unit axis in the joint frame
  double lower = 0, upper = 0;          // rad; continuous joints: -inf, +inf
  double effort_limit = 0;              // N m (0 when the URDF gives none)
  double velocity_limit = 0;            // rad/s (0 when the URDF gives none)
  double damping = 0;                   // N m s/rad (URDF <dynamics>)
  double friction = 0;                  // N m (URDF <dynamics>)
  int dof = -1;                         // degree of freedom index (-1 for fixed joints)
};

// A rigid body of the simulation (see the file comment).
struct BodyInfo {
  std::string name;                      // its moving link's name
  int link = -1;                         // that link's index
  int parent_body = -1;                  // -1 for the root
  int joint = -1;                        // the joint moving it (-1 for the root)
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint frame in the parent body frame
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();       // = its link frame at q = 0
  double mass = 0;                                         // kg, merged
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();         // merged CoM in the body frame
  Eigen::Matrix3d I_com_B = Eigen::Matrix3d::Zero();       // merged inertia about com_B
  std::vector<Shape> collisions;                           // in the body frame
};

class RobotModel {
 public:
  // Reads a URDF file; meshes resolve through `search_path` (see resolve_mesh_uri). The file's
  // own directory and its parent are always searched after the given entries.
  static RobotModel load_urdf_file(const std::filesystem::path& path,
                                   const std::vector<std::filesystem::path>& search_path = {});
  // Reads URDF text; `source_name` names it in messages, `urdf_dir` anchors relative meshes.
  static RobotModel parse_urdf(std::string_view xml, const std::string& source_name,
                               const std::filesystem::path& urdf_dir,
                               const std::vector<std::filesystem::path>& search_path);

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::vector<LinkInfo>& links() const { return links_; }
  const std::vector<JointInfo>& joints() const { return joints_; }
  const std::vector<BodyInfo>& bodies() const { return bodies_; }

  int num_dofs() const { return static_cast<int>(bodies_.size()) - 1; }
  // The joint of degree of freedom `dof`.
  const JointInfo& dof_joint(int dof) const { return joints_[bodies_[dof + 1].joint]; }
  // Indices by name; -1 when absent.
  int find_link(std::string_view name) const;
  int find_joint(std::string_view name) const;
  // The dof of a moving joint; throws std::runtime_error naming `what` when absent or fixed.
  int dof_of(std::string_view joint_name, std::string_view what) const;

  // Sum of every link's mass (kg).
  double total_mass() const { return total_mass_; }

  // Body frames in the world for joint positions q (num_dofs) and a root pose X_WB0.
  std::vector<Eigen::Isometry3d> forward_kinematics(const Eigen::VectorXd& q,
                                                    const Eigen::Isometry3d& X_WB0) const;
  // Pose of a link frame given the body poses from forward_kinematics.
  Eigen::Isometry3d link_pose(const std::vector<Eigen::Isometry3d>& X_WB, int link) const;
  // Lowest world z over every collider, for the body poses given.
  double lowest_collision_z(const std::vector<Eigen::Isometry3d>& X_WB) const;
  // Whole-robot centre of mass in the world for the body poses given.
  Eigen::Vector3d center_of_mass_W(const std::vector<Eigen::Isometry3d>& X_WB) const;

 private:
  std::string name_;
  std::string source_;
  std::vector<LinkInfo> links_;
  std::vector<JointInfo> joints_;
  std::vector<BodyInfo> bodies_;
  double total_mass_ = 0;
};

// Checks an inertia tensor: symmetric positive definite with the triangle inequality on its
// principal moments. Returns "" when valid, else what is wrong (for messages).
std::string inertia_problem(const Eigen::Matrix3d& I);

}  // namespace unipoint
