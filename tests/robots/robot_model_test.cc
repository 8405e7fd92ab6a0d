// The DR02 model and the generic loader: masses, joint groups, inertias, stance height, soles,
// sensor frames, and a second, unrelated humanoid URDF.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

using testing_robots::dr02;
using testing_robots::testdata;

// Sum of every <mass value="..."> in a URDF, read as text (independent of urdfdom).
double urdf_mass_sum(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::string key = "<mass value=\"";
  double sum = 0;
  for (auto pos = text.find(key); pos != std::string::npos; pos = text.find(key, pos + 1))
    sum += std::stod(text.substr(pos + key.size()));
  return sum;
}

TEST(Dr02Model, MassesSumToTheUrdfTotal) {
  const RobotAsset& a = dr02();
  const double urdf_total = urdf_mass_sum(a.config.urdf);
  EXPECT_NEAR(a.model->total_mass(), urdf_total, 1e-9);
  double bodies = 0;
  for (const BodyInfo& b : a.model->bodies()) bodies += b.mass;
  EXPECT_NEAR(bodies, urdf_total, 1e-9);
  EXPECT_NEAR(urdf_total, 75.0, 2.0) << "a DR02-class robot weighs about 75 kg";
  // the Bullet multibody as built carries the same mass
  PhysicsWorld world;
  SimRobot robot(a.model, world.world(), standing_build_options(a, 0.005));
  EXPECT_NEAR(robot.mass(), urdf_total, 1e-9);
}

TEST(Dr02Model, ThirtyOneDofTwentyThreeDrivenEightLocked) {
  const RobotAsset& a = dr02();
  EXPECT_EQ(a.model->num_dofs(), 31);
  int revolute = 0;
  for (const JointInfo& j : a.model->joints()) revolute += j.kind == JointInfo::Kind::kRevolute;
  EXPECT_EQ(revolute, 31);
  EXPECT_EQ(a.num_actions(), 23);
  EXPECT_EQ(a.locked_dofs.size(), 8u);
  // joints whose name contains any of `words`
  auto count = [&](const std::vector<JointEntry>& list, std::initializer_list<const char*> words) {
    int n = 0;
    for (const JointEntry& j : list) {
      bool hit = false;
      for (const char* w : words) hit = hit || j.name.find(w) != std::string::npos;
      n += hit;
    }
    return n;
  };
  EXPECT_EQ(count(a.config.driven_joints, {"hip", "knee", "ankle"}), 12);
  EXPECT_EQ(count(a.config.driven_joints, {"waist"}), 3);
  EXPECT_EQ(count(a.config.driven_joints, {"shoulder", "elbow"}), 8);
  EXPECT_EQ(count(a.config.locked_joints, {"wrist"}), 6);
  EXPECT_EQ(count(a.config.locked_joints, {"head"}), 2);
  EXPECT_DOUBLE_EQ(a.config.action_scale, 0.25);
}

TEST(Dr02Model, EveryInertiaIsPhysical) {
  const RobotAsset& a = dr02();
  for (const LinkInfo& l : a.model->links()) {
    if (l.has_inertial) {
      EXPECT_EQ(inertia_problem(l.I_com_L), "") << l.name;
    }
  }
  for (const BodyInfo& b : a.model->bodies()) EXPECT_EQ(inertia_problem(b.I_com_B), "") << b.name;
}

TEST(Dr02Model, DefaultStanceStandsAtTheBaseHeightTarget) {
  const RobotAsset& a = dr02();
  EXPECT_NEAR(a.config.base_height, 0.885, 1e-12);
  EXPECT_NEAR(a.standing_base_height, a.config.base_height, 0.002);
  // knees slightly bent, soles flat: both feet's sole normals vertical
  const auto X = a.model->forward_kinematics(a.default_q, Eigen::Isometry3d::Identity());
  for (int body : a.foot_bodies) EXPECT_NEAR(X[body].linear()(2, 2), 1.0, 1e-6);
  // overall height about 1.75 m: the LiDAR on the head top
  const double top = a.model->link_pose(X, a.sensor_frame_links[0]).translation().z() +
                     a.standing_base_height;
  EXPECT_NEAR(top, 1.75, 0.05);
}

TEST(Dr02Model, SolesHoldTheSevenByThreeScan) {
  const RobotAsset& a = dr02();
  for (int body : a.foot_bodies) {
    // the lowest box of the foot is its sole
    const Shape* sole = nullptr;
    for (const Shape& s : a.model->bodies()[body].collisions)
      if (s.kind == Shape::Kind::kBox &&
          (!sole || s.X_LS.translation().z() < sole->X_LS.translation().z()))
        sole = &s;
    ASSERT_NE(sole, nullptr);
    // 7 x 3 samples at 0.04 m span 0.24 x 0.08 m; a 1 cm rim on each side
    EXPECT_GE(sole->box_size.x(), 0.24 + 0.02);
    EXPECT_GE(sole->box_size.y(), 0.08 + 0.02);
  }
}

TEST(Dr02Model, SensorFramesSitOnHeadAndTorso) {
  const RobotAsset& a = dr02();
  const RobotModel& m = *a.model;
  ASSERT_EQ(a.sensor_frame_links.size(), 3u);
  const auto& links = m.links();
  EXPECT_EQ(m.bodies()[links[a.sensor_frame_links[0]].body].name, "head_link");
  EXPECT_EQ(m.bodies()[links[a.sensor_frame_links[1]].body].name, "torso_link");
  EXPECT_EQ(m.bodies()[links[a.sensor_frame_links[2]].body].name, "torso_link");
  const auto X = m.forward_kinematics(a.default_q, Eigen::Isometry3d::Identity());
  const Eigen::Isometry3d X_lidar = m.link_pose(X, a.sensor_frame_links[0]);
  // the JT128 dome axis points forward, 5 degrees above the horizon
  const Eigen::Vector3d dome = X_lidar.linear().col(2);
  EXPECT_NEAR(std::asin(dome.z()), 5.0 * M_PI / 180, 1e-6);
  EXPECT_GT(dome.x(), 0.99);
  // cameras look 60 degrees down, one forward and one backward
  const Eigen::Vector3d front = m.link_pose(X, a.sensor_frame_links[1]).linear().col(0);
  const Eigen::Vector3d rear = m.link_pose(X, a.sensor_frame_links[2]).linear().col(0);
  EXPECT_NEAR(std::asin(-front.z()), 60.0 * M_PI / 180, 1e-6);
  EXPECT_NEAR(std::asin(-rear.z()), 60.0 * M_PI / 180, 1e-6);
  EXPECT_GT(front.x(), 0.45);
  EXPECT_LT(rear.x(), -0.45);
  // the torso box contains the torso frame's sensors' base, not the feet
  EXPECT_LT(a.config.torso_box_min_B.z(), 0.0);
  EXPECT_GT(a.config.torso_box_max_B.z(), 0.6);
}

TEST(Dr02Model, IllegalContactBodiesAndFeetResolve) {
  const RobotAsset& a = dr02();
  EXPECT_EQ(a.illegal_contact_bodies.size(), 9u);
  EXPECT_EQ(a.foot_bodies.size(), 2u);
  for (int b : a.illegal_contact_bodies)
    EXPECT_FALSE(a.model->bodies()[b].collisions.empty()) << a.model->bodies()[b].name
                                                          << " can never touch anything";
}

TEST(Dr02Model, VisualMeshesResolveThroughPackagePath) {
  const RobotAsset& a = dr02();
  int meshes = 0;
  for (const LinkInfo& l : a.model->links())
    for (const Shape& v : l.visuals) {
      ASSERT_EQ(v.kind, Shape::Kind::kMesh);
      ASSERT_TRUE(v.mesh);
      EXPECT_FALSE(v.mesh->triangles.empty());
      EXPECT_EQ(v.mesh_file.parent_path().filename(), "meshes");
      ++meshes;
    }
  EXPECT_EQ(meshes, 32);  // every link with a mass has its own mesh
}

TEST(MeshUri, PackageRelativeAndMissing) {
  const std::filesystem::path data = UNIPOINT_TESTDATA_DIR;
  EXPECT_EQ(resolve_mesh_uri("package://testdata/meshes/unit_cube.obj", "/nowhere", {data}),
            data / "meshes/unit_cube.obj");
  EXPECT_EQ(resolve_mesh_uri("package://testdata/meshes/unit_cube.obj", "/nowhere",
                             {data.parent_path()}),
            data.parent_path() / "testdata/meshes/unit_cube.obj");
  EXPECT_EQ(resolve_mesh_uri("meshes/unit_cube.obj", data, {}), data / "meshes/unit_cube.obj");
  try {
    resolve_mesh_uri("package://nope/x.obj", data, {data});
    FAIL() << "resolved a missing package";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("package://nope/x.obj"));
  }
  const TriangleMesh cube = load_triangle_mesh(data / "meshes/unit_cube.obj");
  EXPECT_EQ(cube.vertices.size(), 8u);
  EXPECT_EQ(cube.triangles.size(), 12u);
}

// A second humanoid, unrelated to DR02: the loader and builder need nothing robot-specific.
TEST(OtherHumanoid, MiniBipedLoadsMergesFixedLinksAndStands) {
  const RobotAsset a = load_robot(testdata("mini_biped.yaml"));
  const RobotModel& m = *a.model;
  EXPECT_EQ(m.name(), "mini_biped");
  EXPECT_EQ(m.links().size(), 10u);
  EXPECT_EQ(m.num_dofs(), 7);
  EXPECT_EQ(a.num_actions(), 6);
  EXPECT_EQ(a.locked_dofs.size(), 1u);
  EXPECT_EQ(m.dof_joint(a.locked_dofs[0]).kind, JointInfo::Kind::kContinuous);
  EXPECT_NEAR(m.total_mass(), urdf_mass_sum(a.config.urdf), 1e-12);
  // the 1 kg battery merges into base_link: mass 5, CoM pulled toward it by parallel axes
  const BodyInfo& base = m.bodies()[0];
  EXPECT_EQ(base.name, "base_link");
  EXPECT_NEAR(base.mass, 5.0, 1e-12);
  EXPECT_NEAR(base.com_B.x(), (4.0 * 0 + 1.0 * -0.05) / 5.0, 1e-12);
  EXPECT_NEAR(base.com_B.z(), (4.0 * 0.05 + 1.0 * 0.1) / 5.0, 1e-12);
  const double ixx_expected = 4.0 / 12 * (0.09 + 0.09) + 1.0 / 12 * (0.01 + 0.0025) +
                              4.0 * 0.01 * 0.01 + 1.0 * 0.04 * 0.04;
  EXPECT_NEAR(base.I_com_B(0, 0), ixx_expected, 1e-9);
  // the massless imu frame rides on base_link; its mesh collider is the scaled cube
  EXPECT_EQ(m.links()[a.sensor_frame_links[0]].body, 0);
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_EQ(base.collisions[0].kind, Shape::Kind::kMesh);
  // standing on flat ground under PD for 2 s, without falling or NaN
  testing_robots::StandingScene scene(a);
  const double z0 = scene.robot->base_pose().translation().z();
  const ActuatorScales ones = ActuatorScales::ones(a.num_actions());
  for (int s = 0; s < 400; ++s) scene.step_pd(ones);
  const double z = scene.robot->base_pose().translation().z();
  EXPECT_TRUE(std::isfinite(z));
  EXPECT_NEAR(z, z0, 0.03);
}

}  // namespace
}  // namespace unipoint
