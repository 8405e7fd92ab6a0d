#include "robots/sagittal_mirror.h"

#include <gtest/gtest.h>

#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

const RobotAsset* robot() { return &testing_robots::dr02(); }

TEST(SagittalMirror, PairsLeftWithRightAndFlipsRollAndYawButNotPitch) {
  const JointMirror m = sagittal_mirror(*robot());
  ASSERT_EQ(m.size(), robot()->num_actions());
  auto index = [&](const std::string& name) {
    for (int i = 0; i < m.size(); ++i)
      if (m.names[static_cast<std::size_t>(i)] == name) return i;
    ADD_FAILURE() << name;
    return 0;
  };
  struct Expect { const char* joint; const char* partner; float sign; };
  for (const Expect& e : {Expect{"left_hip_pitch_joint", "right_hip_pitch_joint", 1.0f},
                          Expect{"left_hip_roll_joint", "right_hip_roll_joint", -1.0f},
                          Expect{"right_hip_yaw_joint", "left_hip_yaw_joint", -1.0f},
                          Expect{"left_knee_joint", "right_knee_joint", 1.0f},
                          Expect{"left_ankle_roll_joint", "right_ankle_roll_joint", -1.0f},
                          Expect{"waist_yaw_joint", "waist_yaw_joint", -1.0f},
                          Expect{"waist_roll_joint", "waist_roll_joint", -1.0f},
                          Expect{"waist_pitch_joint", "waist_pitch_joint", 1.0f},
                          Expect{"left_shoulder_roll_joint", "right_shoulder_roll_joint", -1.0f},
                          Expect{"right_elbow_joint", "left_elbow_joint", 1.0f}}) {
    const int i = index(e.joint);
    EXPECT_EQ(m.partner[static_cast<std::size_t>(i)], index(e.partner)) << e.joint;
    EXPECT_EQ(m.sign[static_cast<std::size_t>(i)], e.sign) << e.joint;
  }
  EXPECT_EQ(mirror_joint_name("left_knee_joint"), "right_knee_joint");
  EXPECT_EQ(mirror_joint_name("right_knee_joint"), "left_knee_joint");
  EXPECT_EQ(mirror_joint_name("arm_left_elbow"), "arm_right_elbow");
  EXPECT_EQ(mirror_joint_name("waist_yaw_joint"), "waist_yaw_joint");
}

TEST(SagittalMirror, AnAsymmetricRobotIsRefusedNamingTheJoint) {
  const JointMirror m = sagittal_mirror(*robot());
  int left_knee = 0;
  for (int i = 0; i < m.size(); ++i)
    if (m.names[static_cast<std::size_t>(i)] == "left_knee_joint") left_knee = i;
  RobotAsset stiffer = *robot();
  stiffer.actuators.kp[left_knee] *= 1.5;
  try {
    sagittal_mirror(stiffer);
    FAIL() << "a knee 1.5 x stiffer on one side was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'left_knee_joint'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gains"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("dr02.urdf"), std::string::npos) << e.what();
  }
  RobotAsset bent = *robot();
  bent.default_action_q[left_knee] += 0.1;
  EXPECT_THROW(sagittal_mirror(bent), std::runtime_error);
}

}  // namespace
}  // namespace unipoint
