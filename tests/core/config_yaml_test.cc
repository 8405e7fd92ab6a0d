#include "core/config_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace unipoint {
namespace {

using ::testing::HasSubstr;

// The message of the ConfigError thrown by f, or "" when nothing was thrown.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

struct PhysicsConfig {
  double dt = 0.005;
  int solver_iterations = 10;
  bool sleeping = false;
};

PhysicsConfig read_physics(const ConfigNode& root) {
  MapReader top(root);
  PhysicsConfig cfg;
  if (auto physics = top.child("physics")) {
    MapReader r(*physics);
    r.read("dt", &cfg.dt);
    r.read("solver_iterations", &cfg.solver_iterations);
    r.read("sleeping", &cfg.sleeping);
    r.finish();
  }
  top.finish();
  return cfg;
}

TEST(ConfigYaml, ReadsValuesAndKeepsDefaultsForAbsentKeys) {
  const auto root = ConfigNode::parse("physics:\n  dt: 0.002\n", "sim.yaml");
  const PhysicsConfig cfg = read_physics(root);
  EXPECT_DOUBLE_EQ(cfg.dt, 0.002);
  EXPECT_EQ(cfg.solver_iterations, 10);
  EXPECT_FALSE(cfg.sleeping);
}

TEST(ConfigYaml, MalformedYamlNamesFileLineAndColumn) {
  const std::string msg =
      error_of([] { ConfigNode::parse("physics:\n  dt: [0.1, 0.2\n", "broken.yaml"); });
  EXPECT_THAT(msg, HasSubstr("broken.yaml:"));
  EXPECT_THAT(msg, HasSubstr("malformed YAML"));
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "error must be one line: " << msg;
}

TEST(ConfigYaml, UnknownKeyIsAnErrorListingAcceptedKeys) {
  const auto root = ConfigNode::parse("physics:\n  dt: 0.002\n  solver_iters: 20\n", "sim.yaml");
  const std::string msg = error_of([&] { read_physics(root); });
  EXPECT_THAT(msg, HasSubstr("sim.yaml:3:3"));
  EXPECT_THAT(msg, HasSubstr("key 'physics.solver_iters'"));
  EXPECT_THAT(msg, HasSubstr("unknown key"));
  EXPECT_THAT(msg, HasSubstr("dt, solver_iterations, sleeping"));
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

TEST(ConfigYaml, WrongTypeNamesKeyAndExpectation) {
  const auto root = ConfigNode::parse("physics:\n  dt: fast\n", "sim.yaml");
  const std::string msg = error_of([&] { read_physics(root); });
  EXPECT_EQ(msg, "sim.yaml:2:7: key 'physics.dt': expected a number, got 'fast'");
}

TEST(ConfigYaml, IntegerKeyRejectsFraction) {
  const auto root = ConfigNode::parse("physics:\n  solver_iterations: 2.5\n", "sim.yaml");
  EXPECT_THAT(error_of([&] { read_physics(root); }),
              HasSubstr("key 'physics.solver_iterations': expected an integer, got '2.5'"));
}

TEST(ConfigYaml, MapWhereScalarExpected) {
  const auto root = ConfigNode::parse("physics:\n  dt: {a: 1}\n", "sim.yaml");
  EXPECT_THAT(error_of([&] { read_physics(root); }),
              HasSubstr("key 'physics.dt': expected a number, got a map"));
}

TEST(ConfigYaml, NonFiniteNumberRejected) {
  const auto root = ConfigNode::parse("physics:\n  dt: .nan\n", "sim.yaml");
  EXPECT_THAT(error_of([&] { read_physics(root); }), HasSubstr("expected a finite number"));
}

TEST(ConfigYaml, MissingRequiredKey) {
  const auto root = ConfigNode::parse("terrain:\n  level: 3\n", "t.yaml");
  MapReader top(root);
  MapReader t(*top.child("terrain"));
  int level = 0;
  t.read("level", &level);
  EXPECT_EQ(level, 3);
  const std::string msg = error_of([&] { t.require<std::string>("type"); });
  EXPECT_THAT(msg, HasSubstr("key 'terrain.type': required key is missing (expected a string)"));
}

// A value checked after reading may be a default: failing at its key must work whether or not
// the file has the key (engine/env_config.cc once dereferenced find()'s nullopt here).
TEST(ConfigYaml, FailKeyNamesFileAndKeyWhenTheKeyIsAbsent) {
  const auto root = ConfigNode::parse("env:\n  physics_dt_s: 0.005\n", "train.yaml");
  const ConfigNode env = *root.find("env");
  EXPECT_EQ(error_of([&] { env.fail_key("substeps", "expected at least 1 substep"); }),
            "train.yaml:2:3: key 'env.substeps': expected at least 1 substep "
            "(not in the file: the default value)");
  // at the document root, and on an empty section ("env:" with nothing under it)
  EXPECT_THAT(error_of([&] { root.fail_key("iterations", "expected at least 1 iteration"); }),
              HasSubstr("train.yaml:1:1: key 'iterations': expected at least 1 iteration"));
  const auto empty = ConfigNode::parse("env:\n", "e.yaml");
  // (yaml-cpp marks an empty value where its line ends: 2:1 here)
  EXPECT_THAT(error_of([&] { empty.find("env")->fail_key("substeps", "expected >= 1"); }),
              HasSubstr("e.yaml:2:1: key 'env.substeps': expected >= 1 (not in the file"));
}

TEST(ConfigYaml, FailKeyPointsAtThePresentKey) {
  const auto root = ConfigNode::parse("env:\n  physics_dt_s: 0.005\n  substeps: 0\n", "t.yaml");
  EXPECT_EQ(error_of([&] { root.find("env")->fail_key("substeps", "expected at least 1"); }),
            "t.yaml:3:13: key 'env.substeps': expected at least 1");
}

TEST(ConfigYaml, SequenceElementsCarryIndexInPath) {
  const auto root = ConfigNode::parse("boxes:\n  - {size: 1}\n  - {size: big}\n", "c.yaml");
  MapReader top(root);
  const auto boxes = top.child("boxes")->elements();
  ASSERT_EQ(boxes.size(), 2u);
  MapReader first(boxes[0]);
  EXPECT_DOUBLE_EQ(first.require<double>("size"), 1.0);
  MapReader second(boxes[1]);
  EXPECT_THAT(error_of([&] { second.require<double>("size"); }),
              HasSubstr("c.yaml:3:12: key 'boxes[1].size': expected a number, got 'big'"));
}

TEST(ConfigYaml, DuplicateKeyRejected) {
  const auto root = ConfigNode::parse("dt: 0.1\ndt: 0.2\n", "d.yaml");
  EXPECT_THAT(error_of([&] { MapReader r(root); }), HasSubstr("duplicate key 'dt'"));
}

TEST(ConfigYaml, VectorOfNumbers) {
  const auto root = ConfigNode::parse("gains: [1, 2.5, 3]\nbad: [1, x]\n", "v.yaml");
  MapReader r(root);
  EXPECT_EQ(r.require<std::vector<double>>("gains"), (std::vector<double>{1, 2.5, 3}));
  EXPECT_THAT(error_of([&] { r.require<std::vector<double>>("bad"); }),
              HasSubstr("key 'bad[1]': expected a number, got 'x'"));
}

TEST(ConfigYaml, MissingFileNamesPath) {
  EXPECT_THAT(error_of([] { ConfigNode::load_file("/nonexistent/dir/sim.yaml"); }),
              HasSubstr("/nonexistent/dir/sim.yaml: cannot open for reading"));
}

TEST(ConfigYaml, LoadFileReportsFileName) {
  const auto path = std::filesystem::temp_directory_path() / "unipoint_config_test.yaml";
  std::ofstream(path) << "physics:\n  sleeping: maybe\n";
  const auto root = ConfigNode::load_file(path);
  EXPECT_THAT(error_of([&] { read_physics(root); }),
              HasSubstr(path.string() + ":2:13: key 'physics.sleeping': expected true or false"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace unipoint
