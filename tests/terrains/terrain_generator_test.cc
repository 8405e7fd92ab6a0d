// Every type at levels 0, 4 and 9: the difficulty parameter measured from the mesh by Embree ray
// casts must equal the level's nominal value from the paper's table (+-1 cm, +-0.5 deg).

#include "terrains/terrain_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "ray_probe.h"
#include "terrains/difficulty_table.h"

namespace unipoint {
namespace {

using testing::crossings;
using testing::height_at;
using testing::interval_lengths;
using testing::plateaus;

constexpr double kTolM = 0.01;
constexpr double kTolRad = 0.5 * std::numbers::pi / 180.0;

// the nominal value straight from the paper's numbers: easy + (hard - easy) * level / 9
double nominal(TerrainType type, int row, int level) {
  const DifficultyRange r = difficulty_ranges(type).at(row);
  return r.easy + (r.hard - r.easy) * level / 9.0;
}

double geometry(const TerrainMesh& m, const std::string& name) {
  for (const NamedValue& v : m.meta.geometry) {
    if (v.name == name) return v.value;
  }
  ADD_FAILURE() << "no geometry value " << name;
  return std::nan("");
}

// height profile along the track axis (y = y0), every 2 cm
std::vector<double> profile(const EmbreeScene& s, const TerrainMesh& m, double y0 = 0.0) {
  std::vector<double> out;
  for (double x = m.meta.bounds.x_min + 0.01; x < m.meta.bounds.x_max; x += 0.02) {
    out.push_back(height_at(s, x, y0));
  }
  return out;
}

struct Case {
  TerrainType type;
  int level;
};

class MeasuredDifficulty : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    mesh_ = generate_level_tile(GetParam().type, GetParam().level, 7);
    scene_ = std::make_unique<EmbreeScene>(EmbreeDevice::shared(), mesh_);
  }
  TerrainMesh mesh_;
  std::unique_ptr<EmbreeScene> scene_;
};

TEST_P(MeasuredDifficulty, MatchesTheLevelsNominalValue) {
  const auto [type, level] = GetParam();
  const EmbreeScene& s = *scene_;
  const TerrainMesh& m = mesh_;
  const double want = nominal(type, 0, level);
  const Eigen::Vector3f px(1, 0, 0), my(0, -1, 0);
  SCOPED_TRACE(std::string(terrain_type_name(type)) + " level " + std::to_string(level));

  switch (type) {
    case TerrainType::kStairs: {
      // plateaus along the axis: 0, h, 2h, .., n h, .., h, 0 -> 2n risers of height h
      const std::vector<double> p = plateaus(profile(s, m));
      const int risers = static_cast<int>(geometry(m, "risers"));
      ASSERT_EQ(p.size(), static_cast<std::size_t>(2 * risers + 1));
      for (std::size_t i = 1; i < p.size(); ++i) {
        EXPECT_NEAR(std::abs(p[i] - p[i - 1]), want, kTolM) << "riser " << i;
      }
      break;
    }
    case TerrainType::kPlatform: {
      const std::vector<double> p = plateaus(profile(s, m));
      ASSERT_EQ(p.size(), 3u);
      EXPECT_NEAR(p[1] - p[0], want, kTolM);
      EXPECT_NEAR(p[1] - p[2], want, kTolM);
      break;
    }
    case TerrainType::kGap: {
      // a horizontal ray just below the ground from inside the start ground: the intervals
      // outside solid are the gaps
      const auto c = crossings(s, {0.5f, 0.0f, -0.05f}, px, 50.0);
      const std::vector<double> gaps = interval_lengths(c, true);
      ASSERT_EQ(gaps.size(), static_cast<std::size_t>(geometry(m, "gaps")));
      for (double g : gaps) EXPECT_NEAR(g, want, kTolM);
      // the pit floor is far enough below to end an episode
      const double x_gap = 0.5 + c[0] + 0.5 * gaps[0];  // crossings count from x = 0.5
      EXPECT_LE(height_at(s, x_gap, 0.0), -1.0);
      break;
    }
    case TerrainType::kSlope: {
      // rise over run between neighbouring samples on each ramp
      const std::vector<double> p = profile(s, m);
      std::vector<double> up, down;
      for (std::size_t i = 1; i < p.size(); ++i) {
        const double slope = (p[i] - p[i - 1]) / 0.02;
        if (slope > 0.05) up.push_back(slope);
        if (slope < -0.05) down.push_back(-slope);
      }
      ASSERT_GT(up.size(), 10u);
      ASSERT_GT(down.size(), 10u);
      // the samples straddling a ramp's ends see a partial slope: use the median
      std::sort(up.begin(), up.end());
      std::sort(down.begin(), down.end());
      EXPECT_NEAR(std::atan(up[up.size() / 2]), std::atan(want), kTolRad);
      EXPECT_NEAR(std::atan(down[down.size() / 2]), std::atan(want), kTolRad);
      break;
    }
    case TerrainType::kDiscrete: {
      // every sample over the section is ground (0) or an obstacle top (h)
      const double x0 = geometry(m, "obstacle_start_x"), len = geometry(m, "obstacle_length");
      int on_obstacle = 0;
      for (double x = x0 + 0.01; x < x0 + len; x += 0.05) {
        for (double y = m.meta.bounds.y_min + 0.01; y < m.meta.bounds.y_max; y += 0.05) {
          const double h = height_at(s, x, y);
          if (std::abs(h) < 1e-4) continue;
          EXPECT_NEAR(h, want, kTolM) << "at x " << x << " y " << y;
          ++on_obstacle;
        }
      }
      EXPECT_GT(on_obstacle, 100);
      break;
    }
    case TerrainType::kBeam: {
      // find the pit beside the beam, then shoot across the beam just below its top
      const std::vector<double> side = profile(s, m, 1.5);
      double pit_x = std::nan("");
      for (std::size_t i = 0; i < side.size(); ++i) {
        if (side[i] < -1.0) {
          pit_x = m.meta.bounds.x_min + 0.01 + 0.02 * i;
          break;
        }
      }
      ASSERT_TRUE(std::isfinite(pit_x));
      const auto c = crossings(s, {float(pit_x + 0.5), 3.0f, -0.05f}, my, 6.0);
      ASSERT_EQ(c.size(), 2u);
      EXPECT_NEAR(c[1] - c[0], want, kTolM);
      break;
    }
    case TerrainType::kStones: {
      const double spacing = nominal(type, 1, level);
      // along the axis: start ground | stone | stone | ... | goal ground
      const auto c = crossings(s, {0.5f, 0.0f, -0.05f}, px, 50.0);
      const std::vector<double> gaps = interval_lengths(c, true);
      std::vector<double> solids = interval_lengths(c, false);
      ASSERT_GE(solids.size(), 3u);
      solids.pop_back();  // the goal ground
      for (double g : gaps) EXPECT_NEAR(g, spacing, kTolM);
      for (double sz : solids) EXPECT_NEAR(sz, want, kTolM);
      // across the track through the first stone row
      const float x_row = float(0.5 + c[1] + 0.5 * solids[0]);  // crossings count from x = 0.5
      const auto cy = crossings(s, {x_row, 3.0f, -0.05f}, my, 6.0);
      ASSERT_GE(cy.size(), 6u);
      for (double sz : interval_lengths(cy, true)) EXPECT_NEAR(sz, want, kTolM);
      for (double g : interval_lengths(cy, false)) EXPECT_NEAR(g, spacing, kTolM);
      break;
    }
    case TerrainType::kBarrier: {
      // through the plates at half their height: the solid intervals are the thicknesses
      const auto c = crossings(s, {float(m.meta.start.x), 0.0f, float(0.5 * want)}, px, 50.0);
      ASSERT_EQ(c.size(), 2 * static_cast<std::size_t>(geometry(m, "barriers")));
      for (double t : interval_lengths(c, true)) EXPECT_NEAR(t, 0.04, kTolM);
      for (std::size_t i = 0; i + 1 < c.size(); i += 2) {
        const double x_mid = m.meta.start.x + 0.5 * (c[i] + c[i + 1]);
        EXPECT_NEAR(height_at(s, x_mid, 0.0), want, kTolM);
        EXPECT_NEAR(height_at(s, x_mid, 1.9), want, kTolM);  // across the whole width
      }
      break;
    }
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> out;
  for (TerrainType t : kAllTerrainTypes) {
    for (int level : {0, 4, 9}) out.push_back({t, level});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllTypes, MeasuredDifficulty, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(terrain_type_name(info.param.type)) + "_level" +
                                  std::to_string(info.param.level);
                         });

TEST(TerrainGenerator, MetadataDescribesTheTrack) {
  for (TerrainType t : kAllTerrainTypes) {
    const TerrainMesh m = generate_level_tile(t, 5, 1);
    SCOPED_TRACE(m.meta.type);
    EXPECT_EQ(m.meta.type, terrain_type_name(t));
    EXPECT_EQ(m.meta.level, 5);
    EXPECT_EQ(m.meta.terrain_flag, terrain_index(t));
    ASSERT_EQ(m.meta.difficulty.size(), t == TerrainType::kStones ? 2u : 1u);
    EXPECT_DOUBLE_EQ(m.meta.difficulty[0].value, nominal(t, 0, 5));
    // start on flat ground, goal past the obstacle, inside the bounds
    EXPECT_DOUBLE_EQ(m.meta.start.z, 0.0);
    EXPECT_GT(m.meta.goal_x, geometry(m, "obstacle_start_x") + geometry(m, "obstacle_length"));
    EXPECT_LT(m.meta.goal_x, m.meta.bounds.x_max);
    EXPECT_DOUBLE_EQ(m.meta.time_limit_s, std::ceil((m.meta.goal_x - m.meta.start.x) / 0.5));
    const bool pit = t == TerrainType::kGap || t == TerrainType::kBeam || t == TerrainType::kStones;
    EXPECT_EQ(m.meta.pit_floor_z.has_value(), pit);
    // large triangles only: no tile needs more than a few hundred
    EXPECT_LT(m.num_triangles(), 1000u);
    EXPECT_EQ(m.surface.size(), m.num_triangles());
  }
}

TEST(TerrainGenerator, TheStartAndGoalAreOnGroundAtTrackHeight) {
  for (TerrainType t : kAllTerrainTypes) {
    const TerrainMesh m = generate_level_tile(t, 9, 3);
    const EmbreeScene s(EmbreeDevice::shared(), m);
    EXPECT_NEAR(height_at(s, m.meta.start.x, m.meta.start.y), 0.0, 1e-6) << m.meta.type;
    EXPECT_NEAR(height_at(s, m.meta.goal_x, 0.0), 0.0, 1e-6) << m.meta.type;
  }
}

TEST(TerrainGenerator, DiscreteLayoutFollowsTheSeedAndIsSharedAcrossLevels) {
  const TerrainMesh a = generate_level_tile(TerrainType::kDiscrete, 3, 11);
  const TerrainMesh b = generate_level_tile(TerrainType::kDiscrete, 3, 11);
  const TerrainMesh c = generate_level_tile(TerrainType::kDiscrete, 3, 12);
  const TerrainMesh d = generate_level_tile(TerrainType::kDiscrete, 8, 11);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_NE(a.vertices, c.vertices);
  // same seed, another level: the same footprints (x, y), other heights
  ASSERT_EQ(a.vertices.size(), d.vertices.size());
  bool heights_differ = false;
  for (std::size_t i = 0; i < a.vertices.size(); i += 3) {
    EXPECT_EQ(a.vertices[i], d.vertices[i]);
    EXPECT_EQ(a.vertices[i + 1], d.vertices[i + 1]);
    heights_differ |= a.vertices[i + 2] != d.vertices[i + 2];
  }
  EXPECT_TRUE(heights_differ);
}

TEST(TerrainGenerator, ExactParametersGiveTheRealWorldSettings) {
  // the paper's real-world 70 cm platform is not a level: build it from the value itself
  const double h[] = {0.70};
  const TerrainMesh m = generate_tile(params_with_difficulty(TerrainType::kPlatform, h), 0);
  EXPECT_EQ(m.meta.level, -1);
  EXPECT_DOUBLE_EQ(m.meta.difficulty_value("platform_height"), 0.70);
  const EmbreeScene s(EmbreeDevice::shared(), m);
  EXPECT_NEAR(height_at(s, 4.0, 0.0), 0.70, 1e-6);
  // stones need both of their values
  const double one[] = {0.35};
  EXPECT_THROW(params_with_difficulty(TerrainType::kStones, one), std::runtime_error);
  const double negative[] = {-0.1};
  EXPECT_THROW(params_with_difficulty(TerrainType::kGap, negative), std::runtime_error);
}

TEST(TerrainGenerator, LevelsOutsideZeroToNineAreErrors) {
  for (int bad : {-1, 10, 100}) {
    try {
      generate_level_tile(TerrainType::kStairs, bad, 0);
      FAIL() << "level " << bad << " accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "terrain level " + std::to_string(bad) +
                                           " is out of range (expected 0..9)");
    }
  }
}

}  // namespace
}  // namespace unipoint
