// The malformed-URDF corpus in testdata/bad/: every file gives a one-line std::runtime_error
// that names the file and the offending element — never a crash or a silent load.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "robots/robot_model.h"
#include "tests/robots/robot_test_util.h"

namespace unipoint {
namespace {

using ::testing::HasSubstr;

std::string load_error(const std::string& name) {
  try {
    RobotModel::load_urdf_file(testing_robots::testdata("bad/" + name));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

struct BadCase {
  const char* file;
  std::vector<const char*> expected;  // substrings the message must contain
};

class BadUrdf : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadUrdf, ErrorNamesFileAndElement) {
  const BadCase& c = GetParam();
  const std::string msg = load_error(c.file);
  ASSERT_FALSE(msg.empty()) << c.file << " loaded without an error";
  EXPECT_THAT(msg, HasSubstr(c.file));
  for (const char* e : c.expected) EXPECT_THAT(msg, HasSubstr(e)) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadUrdf,
    ::testing::Values(
        BadCase{"not_xml.urdf", {"not an XML document"}},
        BadCase{"truncated_xml.urdf", {"invalid URDF"}},
        BadCase{"missing_link.urdf", {"forearm", "elbow"}},
        BadCase{"missing_mesh.urdf", {"link 'arm'", "<collision>", "no_such_arm.obj", "not found"}},
        BadCase{"zero_mass.urdf", {"link 'arm'", "<mass value=\"0\">", "must be positive"}},
        BadCase{"negative_mass.urdf", {"link 'arm'", "<mass value=\"-1.5\">", "must be positive"}},
        BadCase{"non_pd_inertia.urdf", {"link 'arm'", "<inertia>", "not positive definite"}},
        BadCase{"triangle_inequality.urdf", {"link 'arm'", "<inertia>", "triangle inequality"}},
        BadCase{"prismatic_joint.urdf", {"joint 'shoulder'", "not supported"}},
        BadCase{"zero_axis.urdf", {"joint 'shoulder'", "<axis xyz>"}}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

TEST(BadUrdf, MissingFileIsAnError) {
  EXPECT_THAT(load_error("no_such_robot.urdf"), HasSubstr("cannot be opened"));
}

TEST(InertiaProblem, AcceptsSolidsAndRejectsTheImpossible) {
  EXPECT_EQ(inertia_problem(Eigen::Vector3d(1, 1, 1).asDiagonal()), "");
  EXPECT_EQ(inertia_problem(Eigen::Vector3d(1, 1, 2).asDiagonal()), "");  // a thin disc: equality
  EXPECT_THAT(inertia_problem(Eigen::Vector3d(1, 1, 2.1).asDiagonal()), HasSubstr("triangle"));
  EXPECT_THAT(inertia_problem(Eigen::Vector3d(0, 1, 1).asDiagonal()),
              HasSubstr("not positive definite"));
  Eigen::Matrix3d asym = Eigen::Matrix3d::Identity();
  asym(0, 1) = 0.1;
  EXPECT_THAT(inertia_problem(asym), HasSubstr("not symmetric"));
}

}  // namespace
}  // namespace unipoint
