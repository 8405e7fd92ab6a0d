// robot.yaml errors: unknown keys, missing keys, references to joints or links the URDF does not
// have, a moving joint that nobody drives or locks, a torque above the URDF's effort limit, a
// default outside the joint limits. Each message names the file and the field.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/config_yaml.h"
#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

using ::testing::HasSubstr;

// The mini biped's robot.yaml with `from` replaced by `to`, written to a temporary file.
std::filesystem::path variant(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(testing_robots::testdata("mini_biped.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!from.empty()) {
    const auto pos = text.find(from);
    if (pos == std::string::npos) throw std::logic_error("variant: '" + from + "' not in yaml");
    text.replace(pos, from.size(), to);
  }
  // the URDF stays in testdata
  text.replace(text.find("urdf: mini_biped.urdf"), 21,
               "urdf: " + testing_robots::testdata("mini_biped.urdf"));
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_robot_config_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::filesystem::path& yaml) {
  try {
    load_robot(yaml);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(RobotConfig, TheVariantHelperLoadsCleanly) {
  EXPECT_EQ(error_of(variant("clean", "", "")), "");
}

TEST(RobotConfig, UnknownKeyIsAnError) {
  const std::string msg = error_of(variant("unknown", "base_height: 0.5", "base_height: 0.5\nbase_hieght: 1"));
  EXPECT_THAT(msg, HasSubstr("unknown.yaml"));
  EXPECT_THAT(msg, HasSubstr("base_hieght"));
}

TEST(RobotConfig, UnknownKeyInsideAnActuatorIsAnError) {
  const std::string msg = error_of(variant("kp_typo", "{kp: 80, kd: 2,", "{kpp: 80, kp: 80, kd: 2,"));
  EXPECT_THAT(msg, HasSubstr("actuator_types.leg.kpp"));
}

TEST(RobotConfig, MissingGainIsAnError) {
  EXPECT_THAT(error_of(variant("no_kd", "kp: 80, kd: 2,", "kp: 80,")),
              HasSubstr("actuator_types.leg.kd"));
}

TEST(RobotConfig, JointMissingFromTheUrdf) {
  const std::string msg = error_of(variant("bad_joint", "name: l_knee,", "name: l_kneee,"));
  EXPECT_THAT(msg, HasSubstr("driven_joints"));
  EXPECT_THAT(msg, HasSubstr("l_kneee"));
}

TEST(RobotConfig, MovingJointNeitherDrivenNorLocked) {
  const std::string msg = error_of(variant("unlisted", "  - {name: neck, actuator: neck}\n", ""));
  EXPECT_THAT(msg, HasSubstr("'neck'"));
  EXPECT_THAT(msg, HasSubstr("neither in driven_joints nor in locked_joints"));
}

TEST(RobotConfig, PeakTorqueAboveTheUrdfEffortLimit) {
  const std::string msg = error_of(variant("strong", "peak_torque: 60,", "peak_torque: 90,"));
  EXPECT_THAT(msg, HasSubstr("peak_torque 90"));
  EXPECT_THAT(msg, HasSubstr("effort limit 60"));
}

TEST(RobotConfig, DefaultOutsideTheJointLimits) {
  const std::string msg = error_of(variant("bent", "name: l_knee, actuator: leg, default: 0.4",
                                           "name: l_knee, actuator: leg, default: 2.5"));
  EXPECT_THAT(msg, HasSubstr("l_knee"));
  EXPECT_THAT(msg, HasSubstr("outside its limits"));
}

TEST(RobotConfig, UnknownActuatorTypeAndLink) {
  EXPECT_THAT(error_of(variant("no_type", "{name: l_hip, actuator: leg,", "{name: l_hip, actuator: arm,")),
              HasSubstr("unknown actuator type 'arm'"));
  EXPECT_THAT(error_of(variant("no_foot", "feet: [l_foot, r_foot]", "feet: [l_foot, r_toe]")),
              HasSubstr("feet: link 'r_toe'"));
}

TEST(RobotConfig, KneeSpeedMustBeBelowMaxSpeed) {
  EXPECT_THAT(error_of(variant("speeds", "knee_speed: 5, max_speed: 10}}\n  neck",
                               "knee_speed: 12, max_speed: 10}}\n  neck")),
              HasSubstr("max_speed > knee_speed"));
}

}  // namespace
}  // namespace unipoint
