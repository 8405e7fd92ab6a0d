#include "engine/observation_mirror.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/env.h"
#include "terrains/terrain_generator.h"

namespace unipoint {
namespace {

std::shared_ptr<const RobotAsset> robot() {
  static const auto asset = std::make_shared<const RobotAsset>(load_robot(default_robot_yaml()));
  return asset;
}

const ObservationMirror& mirror() {
  static const ObservationMirror m(sagittal_mirror(*robot()));
  return m;
}

TEST(ObservationMirror, EveryFieldsMapIsItsOwnInverseAndCoversItsRow) {
  Observation obs;
  obs.allocate(2, kAllObsFields);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int f = 0; f < kNumObsFields; ++f)
    for (float& v : obs.field(static_cast<ObsField>(f)).data) v = u(rng);
  Observation once, twice;
  mirror().mirror(obs, kAllObsFields, &once);
  mirror().mirror(once, kAllObsFields, &twice);
  for (int f = 0; f < kNumObsFields; ++f) {
    const auto field = static_cast<ObsField>(f);
    EXPECT_EQ(twice.field(field).data, obs.field(field).data) << obs_field_name(field);
    if (field != ObsField::kTokenMask) {  // a valid token stays valid
      EXPECT_NE(once.field(field).data, obs.field(field).data) << obs_field_name(field) << " is left as it was";
    }
    EXPECT_EQ(mirror().field(field).size(), obs.field(field).row_size()) << obs_field_name(field);
  }
}

TEST(ObservationMirror, VectorsCommandsClockAndGridsAreReflectedInTheSagittalPlane) {
  Observation obs;
  obs.allocate(1, kAllObsFields);
  auto frame = [](Observation& o, int t) { return o.proprio_history.row(0).data() + t * ProprioLayout::kSize; };
  float* f = frame(obs, kProprioHistory - 1);
  f[ProprioLayout::kAngVel + 0] = 0.1f, f[ProprioLayout::kAngVel + 1] = 0.2f, f[ProprioLayout::kAngVel + 2] = 0.3f;
  f[ProprioLayout::kGravity + 0] = 0.4f, f[ProprioLayout::kGravity + 1] = 0.5f, f[ProprioLayout::kGravity + 2] = -0.6f;
  const JointMirror joints = sagittal_mirror(*robot());
  int left_hip_roll = -1, right_hip_roll = -1;
  for (int i = 0; i < joints.size(); ++i) {
    if (joints.names[static_cast<std::size_t>(i)] == "left_hip_roll_joint") left_hip_roll = i;
    if (joints.names[static_cast<std::size_t>(i)] == "right_hip_roll_joint") right_hip_roll = i;
  }
  ASSERT_GE(left_hip_roll, 0);
  ASSERT_GE(right_hip_roll, 0);
  f[ProprioLayout::kJointPos + left_hip_roll] = 0.25f;  // the left leg spread outwards (+x roll)
  obs.command.data = {0.8f, 0.1f, 0.3f};
  obs.gait_clock.data = {0.6f, 0.8f};
  obs.height_map.data[0 * kHeightMapNy + 0] = 0.7f;  // x = -0.8 m, y = -0.5 m (the right side)
  obs.tokens.data[0] = 1.0f, obs.tokens.data[1] = 0.5f, obs.tokens.data[2] = -0.2f, obs.tokens.data[3] = 2.0f;
  obs.depth.data[5] = 1.5f;  // front camera, row 0, column 5
  Observation m;
  mirror().mirror(obs, kAllObsFields, &m);
  const float* g = frame(m, kProprioHistory - 1);
  EXPECT_EQ(g[ProprioLayout::kAngVel + 0], -0.1f);  // roll rate: axial
  EXPECT_EQ(g[ProprioLayout::kAngVel + 1], 0.2f);
  EXPECT_EQ(g[ProprioLayout::kAngVel + 2], -0.3f);  // yaw rate
  EXPECT_EQ(g[ProprioLayout::kGravity + 0], 0.4f);
  EXPECT_EQ(g[ProprioLayout::kGravity + 1], -0.5f);  // leaning left becomes leaning right
  EXPECT_EQ(g[ProprioLayout::kGravity + 2], -0.6f);
  // the right leg spread outwards: a negative roll about +x
  EXPECT_EQ(g[ProprioLayout::kJointPos + right_hip_roll], -0.25f);
  EXPECT_EQ(g[ProprioLayout::kJointPos + left_hip_roll], 0.0f);
  EXPECT_EQ(m.command.data, (std::vector<float>{0.8f, -0.1f, -0.3f}));
  EXPECT_EQ(m.gait_clock.data, (std::vector<float>{-0.6f, -0.8f}));
  EXPECT_EQ(m.height_map.data[0 * kHeightMapNy + (kHeightMapNy - 1)], 0.7f);  // y = +0.5 m
  EXPECT_EQ(m.tokens.data[1], -0.5f);
  EXPECT_EQ(m.tokens.data[3], 2.0f);  // the frame encoding
  EXPECT_EQ(m.depth.data[kDepthWidth - 1 - 5], 1.5f);
}

// The physics check of the maps: the robot driven by an asymmetric action sequence, and the robot
// driven by its mirror image, observe mirror images of each other. A wrong sign or partner in the
// maps shows as a difference of twice the motion itself. Bullet's sequential contact solver is not
// exactly symmetric (a standing robot already sways in roll and yaw by a few hundredths of a rad/s,
// identically in both runs), so the base's rates are compared to a share of their size, the joint
// angles (which follow their PD targets) to 0.02 rad.
TEST(ObservationMirror, TheMirroredActionSequenceMakesTheRobotObserveTheMirroredProprioception) {
  TerrainTile tile;
  tile.mesh = std::make_shared<const TerrainMesh>(generate_level_tile(TerrainType::kStairs, 0, 7));
  tile.bullet = std::make_shared<const BulletTerrain>(*tile.mesh);
  tile.embree = std::make_shared<const EmbreeScene>(EmbreeDevice::shared(), *tile.mesh);
  EnvConfig c;
  c.domain_randomization = false;
  c.obs_noise.enabled = false;
  Env a(robot(), c, 1, 0), b(robot(), c, 1, 0);
  a.reset(tile, 0, Eigen::Vector3d::Zero());
  b.reset(tile, 0, Eigen::Vector3d::Zero());
  const ObsFieldMask mask = field_bit(ObsField::kProprioHistory);
  Observation oa, ob, mirrored;
  oa.allocate(1, mask);
  ob.allocate(1, mask);
  constexpr int kFrame = ProprioLayout::kSize;
  std::vector<double> signal_sq(kFrame, 0.0), difference_sq(kFrame, 0.0), largest_difference(kFrame, 0.0),
      largest_signal(kFrame, 0.0);
  for (int step = 0; step < 50; ++step) {  // 0.5 s standing, then 0.5 s of twisting and lifting
    Eigen::VectorXf action = Eigen::VectorXf::Zero(kNumActions);
    const float s = step < 25 ? 0.0f : static_cast<float>(std::sin(0.2 * (step - 25)));
    for (int i = 0; i < kNumActions; ++i) action[i] = 0.3f * s * static_cast<float>(((i * 7) % 5) - 2) / 2.0f;
    Eigen::VectorXf mirrored_action(kNumActions);
    mirror().action().apply(action.data(), mirrored_action.data());
    ASSERT_FALSE(a.step(action.cast<double>()).done()) << step;
    ASSERT_FALSE(b.step(mirrored_action.cast<double>()).done()) << step;
    a.write_observation(mask, 0, &oa);
    b.write_observation(mask, 0, &ob);
    mirror().mirror(oa, mask, &mirrored);
    const std::size_t last = (kProprioHistory - 1) * kFrame;
    for (std::size_t k = 0; k < kFrame; ++k) {
      const double v = ob.proprio_history.data[last + k], d = v - mirrored.proprio_history.data[last + k];
      signal_sq[k] += v * v;
      difference_sq[k] += d * d;
      largest_signal[k] = std::max(largest_signal[k], std::abs(v));
      largest_difference[k] = std::max(largest_difference[k], std::abs(d));
    }
  }
  // the base's angular velocity and gravity: where they moved, the mirror matches to 35% rms
  int rates_checked = 0;
  for (int k = ProprioLayout::kAngVel; k < ProprioLayout::kGravity + 3; ++k) {
    if (std::sqrt(signal_sq[k] / 50) < 0.02) continue;
    ++rates_checked;
    EXPECT_LT(std::sqrt(difference_sq[k]), 0.35 * std::sqrt(signal_sq[k])) << "proprio component " << k;
  }
  EXPECT_GE(rates_checked, 3) << "the sequence hardly moved the base";
  EXPECT_GT(std::sqrt(signal_sq[ProprioLayout::kAngVel + 0] / 50), 0.02) << "no roll: the roll sign goes unchecked";
  EXPECT_GT(std::sqrt(signal_sq[ProprioLayout::kAngVel + 2] / 50), 0.02) << "no yaw: the yaw sign goes unchecked";
  // every joint the sequence moves by more than 0.04 rad is where the mirror puts it
  int joints_checked = 0;
  for (int i = 0; i < kNumActions; ++i) {
    const std::size_t k = static_cast<std::size_t>(ProprioLayout::kJointPos + i);
    EXPECT_LT(largest_difference[k], 0.02) << "joint " << sagittal_mirror(*robot()).names[static_cast<std::size_t>(i)];
    if (largest_signal[k] > 0.04) ++joints_checked;
    EXPECT_EQ(largest_difference[static_cast<std::size_t>(ProprioLayout::kPrevAction + i)], 0.0);
  }
  EXPECT_GE(joints_checked, 15);
}

}  // namespace
}  // namespace unipoint
