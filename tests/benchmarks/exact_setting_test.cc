// The exact-value settings of the shipped protocols: each tile, measured by ray
// casts into its Embree scene (not read from its metadata), has the dimension its setting states
// (+-1 cm, +-0.5 deg); backward settings are walked from the far end; bad settings are refused
// with messages that name the key.

#include "benchmarks/exact_setting.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "benchmarks/protocol.h"
#include "tests/terrains/ray_probe.h"

namespace unipoint {
namespace {

using ::testing::HasSubstr;
using testing::height_at;

constexpr double kCm = 0.01;
constexpr double kHalfDeg = 0.5;

struct Interval {
  double a = 0, b = 0;
  double length() const { return b - a; }
};

// Runs along the segment p(t) = origin + t * dir, t in [0, t_max], where `inside(height)` holds:
// sampled every 5 mm, each edge refined by bisection to 0.1 mm.
std::vector<Interval> runs(const EmbreeScene& scene, Eigen::Vector2d origin, Eigen::Vector2d dir,
                           double t_max, const std::function<bool(double)>& inside) {
  const auto in = [&](double t) {
    const Eigen::Vector2d p = origin + t * dir;
    const double h = height_at(scene, p.x(), p.y());
    return !std::isnan(h) && inside(h);
  };
  const auto edge = [&](double lo, double hi) {  // in(lo) != in(hi)
    const bool at_lo = in(lo);
    while (hi - lo > 1e-4) {
      const double mid = 0.5 * (lo + hi);
      (in(mid) == at_lo ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  std::vector<Interval> out;
  constexpr double kStep = 0.005;
  bool prev = in(0.0);
  double start = 0.0;
  for (double t = kStep; t <= t_max + 1e-9; t += kStep) {
    const bool now = in(t);
    if (now && !prev) start = edge(t - kStep, t);
    if (!now && prev) out.push_back({start, edge(t - kStep, t)});
    prev = now;
  }
  if (prev) out.push_back({start, t_max});
  return out;
}

// Heights along the track axis, every 2 mm from the spawn to the goal line (either direction).
std::vector<double> axis_profile(const EmbreeScene& scene, const TerrainMesh& mesh) {
  std::vector<double> h;
  const double x0 = std::min(mesh.meta.start.x, mesh.meta.goal_x);
  const double x1 = std::max(mesh.meta.start.x, mesh.meta.goal_x);
  for (double x = x0; x <= x1; x += 0.002) h.push_back(height_at(scene, x, 0.0));
  return h;
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

struct Measured {
  std::string what;
  double value = 0, expected = 0, tolerance = 0;
};

// Measures the stated dimension(s) of one setting's tile from its geometry alone.
std::vector<Measured> measure(const ExactSetting& s, const TerrainMesh& mesh,
                              const EmbreeScene& scene) {
  const double x_min = mesh.meta.bounds.x_min, x_len = mesh.meta.bounds.x_max - x_min;
  const auto pit = [](double h) { return h < -1.0; };
  const auto top = [](double h) { return h > -1.0; };
  std::vector<Measured> out;
  switch (s.type) {
    case TerrainType::kStairs: {
      // every riser between consecutive plateaus of the axis profile is one step height
      const auto levels = testing::plateaus(axis_profile(scene, mesh), 1e-3);
      EXPECT_GE(levels.size(), 3u);
      for (std::size_t i = 1; i < levels.size(); ++i) {
        out.push_back({"riser " + std::to_string(i), std::abs(levels[i] - levels[i - 1]),
                       s.values[0], kCm});
      }
      // every tread of both flights, as the run of the axis where the ground is at its height
      // (the landing, at the top, is not a tread)
      const StairsParams defaults;
      const double tread = s.stairs_tread_m > 0 ? s.stairs_tread_m : defaults.tread_m;
      for (int i = 1; i < defaults.risers; ++i) {
        const double z = i * s.values[0];
        const auto treads = runs(scene, {x_min, 0}, {1, 0}, x_len,
                                 [z](double h) { return std::abs(h - z) < 2e-3; });
        EXPECT_EQ(treads.size(), 2u) << "tread " << i << ": one on the way up, one down";
        for (const auto& t : treads) {
          out.push_back({"tread " + std::to_string(i), t.length(), tread, kCm});
        }
      }
      break;
    }
    case TerrainType::kSlope: {
      // the steepest stretch of the axis profile, as an angle (1 cm baseline)
      std::vector<double> angles;
      for (double x = x_min; x + 0.01 < x_min + x_len; x += 0.01) {
        const double dz = height_at(scene, x + 0.01, 0) - height_at(scene, x, 0);
        const double deg = std::atan2(std::abs(dz), 0.01) * 180.0 / std::numbers::pi;
        if (deg > 1.0) angles.push_back(deg);
      }
      EXPECT_GT(angles.size(), 100u) << "a ramp of a few metres";
      std::sort(angles.begin(), angles.end());
      out.push_back({"incline (deg)", angles[angles.size() / 2],
                     std::atan(s.values[0]) * 180.0 / std::numbers::pi, kHalfDeg});
      break;
    }
    case TerrainType::kPlatform:
    case TerrainType::kBarrier:
      // the highest surface over the ground (z = 0 at the spawn)
      out.push_back({"height", max_of(axis_profile(scene, mesh)) -
                                   height_at(scene, mesh.meta.start.x, 0), s.values[0], kCm});
      break;
    case TerrainType::kGap: {
      const auto gaps = runs(scene, {x_min, 0}, {1, 0}, x_len, pit);
      EXPECT_GE(gaps.size(), 1u);
      for (const auto& g : gaps) out.push_back({"gap", g.length(), s.values[0], kCm});
      break;
    }
    case TerrainType::kBeam: {
      // the pit beside the beam locates it; across it, the beam top is the one run that stays up
      const auto pits = runs(scene, {x_min, 1.0}, {1, 0}, x_len, pit);
      EXPECT_EQ(pits.size(), 1u);
      if (pits.empty()) break;
      const double x = 0.5 * (pits[0].a + pits[0].b);
      const auto tops = runs(scene, {x, -1.9}, {0, 1}, 3.8, top);
      EXPECT_EQ(tops.size(), 1u);
      for (const auto& t : tops) out.push_back({"beam width", t.length(), s.values[0], kCm});
      break;
    }
    case TerrainType::kStones: {
      // along the axis: ground, then stone, gap, stone, ..., gap, ground
      const auto tops = runs(scene, {x_min, 0}, {1, 0}, x_len, top);
      const auto gaps = runs(scene, {x_min, 0}, {1, 0}, x_len, pit);
      EXPECT_GE(tops.size(), 4u);
      for (std::size_t i = 1; i + 1 < tops.size(); ++i) {
        out.push_back({"stone " + std::to_string(i), tops[i].length(), s.values[0], kCm});
      }
      for (std::size_t i = 0; i < gaps.size(); ++i) {
        out.push_back({"spacing " + std::to_string(i), gaps[i].length(), s.values[1], kCm});
      }
      break;
    }
    case TerrainType::kDiscrete: {
      // every box has the stated height: the highest point of the track over the ground, on a
      // 2 cm grid (box tops are flat and at least 20 cm wide)
      double highest = -INFINITY;
      for (double y = -1.0; y <= 1.0; y += 0.02) {
        for (double x = x_min; x < x_min + x_len; x += 0.02) highest = std::max(highest, height_at(scene, x, y));
      }
      out.push_back({"box height", highest - height_at(scene, mesh.meta.start.x, 0), s.values[0], 1e-3});
      break;
    }
  }
  return out;
}

// `max_relative_error` tightens each tolerance to that share of the stated value (low obstacles,
// where a 1 cm tolerance would be a third of a 3 cm step).
void check_protocol_tiles(const std::string& protocol_name, std::size_t expected_settings,
                          double max_relative_error = INFINITY) {
  const Protocol p = load_protocol(protocol_name);
  ASSERT_EQ(p.settings.size(), expected_settings) << protocol_name;
  const auto device = EmbreeDevice::shared();
  for (const ExactSetting& s : p.settings) {
    SCOPED_TRACE(protocol_name + "/" + s.name);
    const TerrainMesh mesh = make_setting_tile(s, p.run_seed);
    const EmbreeScene scene(device, mesh, s.name);
    EXPECT_EQ(mesh.meta.level, -1);
    EXPECT_TRUE(mesh.meta.exact_parameters) << "the metadata must say the values are exact";
    const auto measured = measure(s, mesh, scene);
    EXPECT_FALSE(measured.empty());
    for (const Measured& m : measured) {
      EXPECT_NEAR(m.value, m.expected, std::min(m.tolerance, max_relative_error * std::abs(m.expected))) << m.what;
    }
  }
}

TEST(ExactSetting, RealworldTilesHaveTheirStatedDimensionsByRayCast) {
  check_protocol_tiles("realworld", 10);
}

TEST(ExactSetting, OcclusionTilesHaveTheirStatedDimensionsByRayCast) {
  check_protocol_tiles("occlusion", 2);
}

TEST(ExactSetting, LowObstacleTilesHaveTheirStatedDimensionsByRayCast) {
  check_protocol_tiles("low_obstacles", 10, 0.1);
}

// Nine stairs: 3, 6 and 10 cm risers on the generator's 0.30 m treads and on 0.40 and 0.50 m
// ones (`tread:`), each tread measured along the axis.
TEST(ExactSetting, StairsTreadTilesHaveTheirStatedDimensionsByRayCast) {
  check_protocol_tiles("stairs_tread", 9, 0.1);
  const Protocol p = load_protocol("stairs_tread");
  EXPECT_EQ(p.settings[0].stairs_tread_m, 0.0) << "no tread key: the generator's";
  EXPECT_EQ(p.settings[2].stairs_tread_m, 0.50);
  // a deeper tread makes a longer flight and so a later goal line, with a longer time limit
  const TerrainMesh t30 = make_setting_tile(p.settings[3], p.run_seed);
  const TerrainMesh t50 = make_setting_tile(p.settings[5], p.run_seed);
  EXPECT_NEAR(t50.meta.goal_x - t30.meta.goal_x, 10 * (0.50 - 0.30), 1e-9);
  EXPECT_GT(t50.meta.time_limit_s, t30.meta.time_limit_s);
}

// The flat track (benchmarks/protocols/flat.yaml) has nothing to step over: along the axis and
// 1 m either side of it, from the spawn to the goal line, the ground stays within 2 mm of the
// spawn's height, and the goal line is the usual distance ahead.
TEST(ExactSetting, TheFlatTrackIsFlatToWithinTwoMillimetresByRayCast) {
  const Protocol p = load_protocol("flat");
  ASSERT_EQ(p.settings.size(), 1u);
  const TerrainMesh mesh = make_setting_tile(p.settings[0], p.run_seed);
  const EmbreeScene scene(EmbreeDevice::shared(), mesh, "flat");
  const double z0 = height_at(scene, mesh.meta.start.x, 0.0);
  double lo = INFINITY, hi = -INFINITY;
  for (double y : {-1.0, 0.0, 1.0}) {
    for (double x = mesh.meta.start.x; x <= mesh.meta.goal_x; x += 0.005) {
      const double h = height_at(scene, x, y);
      ASSERT_FALSE(std::isnan(h)) << "a hole at x " << x << ", y " << y;
      lo = std::min(lo, h - z0);
      hi = std::max(hi, h - z0);
    }
  }
  EXPECT_LT(hi, 2e-3);
  EXPECT_GT(lo, -2e-3);
  EXPECT_GT(mesh.meta.goal_x - mesh.meta.start.x, 5.0) << "a track long enough to show walking";
}

TEST(ExactSetting, RealworldValuesAreThePapersPhysicalDimensions) {
  const Protocol p = load_protocol("realworld");
  std::map<std::string, std::vector<double>> v;
  for (const auto& s : p.settings) v[s.name] = s.values;
  EXPECT_EQ(v["stairs_20cm"], std::vector<double>{0.20});
  EXPECT_NEAR(v["slope_20deg"].at(0), std::tan(20.0 * std::numbers::pi / 180.0), 1e-12);
  EXPECT_EQ(v["platform_70cm"], std::vector<double>{0.70});  // between levels 6 and 7
  EXPECT_EQ(v["gap_100cm"], std::vector<double>{1.00});
  EXPECT_EQ(v["stones_35cm_30cm"], (std::vector<double>{0.35, 0.30}));
  EXPECT_EQ(v["barrier_45cm"], std::vector<double>{0.45});
  EXPECT_EQ(p.episodes_per_method(), 10u * 20u) << "20 trials per setting";
}

TEST(ExactSetting, BackwardStairsStartAtTheFarEndUnderABackwardCommand) {
  const Protocol p = load_protocol("realworld");
  const auto it = std::find_if(p.settings.begin(), p.settings.end(),
                               [](const ExactSetting& s) { return s.backward; });
  ASSERT_NE(it, p.settings.end());
  const TerrainMesh fwd = generate_tile(params_with_difficulty(it->type, it->values), 0, -1);
  const TerrainMesh back = make_setting_tile(*it, 0);
  EXPECT_EQ(back.meta.direction, -1);
  EXPECT_GT(back.meta.start.x, back.meta.goal_x);
  EXPECT_DOUBLE_EQ(back.meta.start.x - back.meta.goal_x, fwd.meta.goal_x - fwd.meta.start.x)
      << "the same distance to walk";
  EXPECT_EQ(back.vertices, fwd.vertices) << "the same stairs, walked the other way";
  EXPECT_EQ(back.meta.start.yaw, 0.0) << "facing +x: walking backward";
  // the whole obstacle lies between the spawn and the goal line
  const EmbreeScene scene(EmbreeDevice::shared(), back, "back");
  for (double x = back.meta.bounds.x_min; x < back.meta.bounds.x_max; x += 0.01) {
    if (height_at(scene, x, 0) > 1e-3) {
      EXPECT_GT(x, back.meta.goal_x);
      EXPECT_LT(x, back.meta.start.x);
    }
  }
  // the plan gives its episodes the negated command, the others the forward one
  for (const EpisodeSpec& e : plan_episodes(p)) {
    EXPECT_EQ(e.key.level, -1);
    EXPECT_EQ(e.command_vx_mps, e.key.terrain == it->name ? -1.0 : 1.0) << e.key.terrain;
  }
}

std::string error_of(const std::string& yaml) {
  try {
    read_protocol(ConfigNode::parse(yaml, "p.yaml"));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ExactSetting, BadSettingsAreRefusedNamingTheKey) {
  const std::string head = "name: t\nmethods: [blind]\n";
  EXPECT_THAT(error_of(head + "settings:\n  - {name: p, terrain: platform}\n"),
              HasSubstr("missing 'platform_height'"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: p, terrain: platform, height: 0.5}\n"),
              HasSubstr("missing 'platform_height'"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: p, terrain: platform, platform_height: 0.5,"
                              " heigth: 1}\n"),
              HasSubstr("heigth"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: p, terrain: platfrom, platform_height: 0.5}\n"),
              HasSubstr("platfrom"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: p, terrain: gap, gap_width: -0.5}\n"),
              HasSubstr("gap_width"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: s, terrain: slope, incline_deg: 95}\n"),
              HasSubstr("incline_deg"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: s, terrain: slope, incline_deg: 20, "
                              "incline_rise_over_run: 0.3}\n"),
              HasSubstr("not both"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: gap, terrain: gap, gap_width: 0.5}\n"),
              HasSubstr("named like a terrain type"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: g, terrain: gap, gap_width: 0.5, "
                              "direction: sideways}\n"),
              HasSubstr("'forward' or 'backward'"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: g, terrain: gap, gap_width: 0.5}\n"
                              "  - {name: g, terrain: gap, gap_width: 0.7}\n"),
              HasSubstr("duplicate setting 'g'"));
  EXPECT_THAT(error_of(head + "terrains: [gap]\nsettings:\n  - {name: g, terrain: gap, "
                              "gap_width: 0.5}\n"),
              HasSubstr("not both"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: g, terrain: gap, gap_width: 0.5, tread: 0.4}\n"),
              HasSubstr("only a stairs setting has a tread"));
  EXPECT_THAT(error_of(head + "settings:\n  - {name: s, terrain: stairs, step_height: 0.1, "
                              "tread: -0.4}\n"),
              HasSubstr("key 'settings[0].tread': expected a positive depth"));
  EXPECT_THAT(error_of(head + "settings: []\n"), HasSubstr("at least one setting"));
}

}  // namespace
}  // namespace unipoint
