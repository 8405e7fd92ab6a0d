#include "benchmarks/protocol.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

namespace unipoint {
namespace {

using ::testing::HasSubstr;

Protocol small(const std::string& extra = "") {
  return read_protocol(ConfigNode::parse("name: t\nmethods: [a, b]\nterrains: [stairs, gap]\n"
                                         "levels: [0, 9]\ntraining_seeds: 2\nenvs: 3\nrollouts: 2\n" +
                                             extra,
                                         "t.yaml"));
}

// the message of what `f` throws, "" when it does not throw
template <class F>
std::string thrown_by(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string error_of(const std::string& yaml) {
  return thrown_by([&] { read_protocol(ConfigNode::parse(yaml, "p.yaml")); });
}

TEST(Protocol, PlanCountsAndCanonicalOrder) {
  const Protocol p = small();
  const auto plan = plan_episodes(p);
  ASSERT_EQ(plan.size(), 2u * 2 * 2 * 2 * 3 * 2);
  EXPECT_EQ(plan.front().key, (EpisodeKey{"a", "nominal", "stairs", 0, 0, 0, 0}));
  EXPECT_EQ(plan[1].key, (EpisodeKey{"a", "nominal", "stairs", 0, 0, 0, 1}));
  EXPECT_EQ(plan.back().key, (EpisodeKey{"b", "nominal", "gap", 9, 1, 2, 1}));
  for (std::size_t i = 0; i < plan.size(); ++i) EXPECT_EQ(plan[i].plan_index, i);
}

TEST(Protocol, EpisodeSeedsPairMethodsAndDifferOtherwise) {
  const auto plan = plan_episodes(small());
  const std::size_t half = plan.size() / 2;
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < half; ++i) {
    EXPECT_EQ(plan[i].episode_seed, plan[i + half].episode_seed) << "methods must share episodes";
    seeds.insert(plan[i].episode_seed);
  }
  EXPECT_EQ(seeds.size(), half) << "distinct episodes must get distinct seeds";
  // the run seed changes every episode
  const auto other = plan_episodes(small("run_seed: 1\n"));
  EXPECT_NE(other[0].episode_seed, plan[0].episode_seed);
}

// An episode under a degradation condition is its nominal twin's episode with the condition
// applied: the same seed, so the same tile, start, randomization and stream draws. And the
// nominal seeds are those a protocol without conditions gives (results/quick's stay valid).
TEST(Protocol, ConditionsPairTheirEpisodesWithTheNominalOnes) {
  const auto plain = plan_episodes(small());
  const auto plan = plan_episodes(small(
      "conditions: [{name: nominal}, {name: point_loss_10, degradation: {dropout: 0.1}},\n"
      "             {name: cameras_off, degradation: {camera_front_off: true, camera_rear_off: true}}]\n"));
  ASSERT_EQ(plan.size(), 3 * plain.size());
  std::map<std::tuple<std::string, std::string, int, int, int, int>, std::set<std::string>> names;
  std::map<std::tuple<std::string, std::string, int, int, int, int>, std::set<std::uint64_t>> seeds;
  for (const auto& s : plan) {
    const auto& k = s.key;
    const auto twin = std::make_tuple(k.method, k.terrain, k.level, k.seed, k.env, k.rollout);
    names[twin].insert(k.condition);
    seeds[twin].insert(s.episode_seed);
  }
  ASSERT_EQ(names.size(), plain.size());
  std::set<std::uint64_t> distinct;
  for (const auto& [twin, conditions] : names) {
    EXPECT_EQ(conditions.size(), 3u);
    ASSERT_EQ(seeds[twin].size(), 1u) << "one episode's conditions must share its seed";
    distinct.insert(*seeds[twin].begin());
  }
  EXPECT_EQ(distinct.size(), plain.size() / 2) << "distinct episodes must get distinct seeds";
  // the nominal rows' seeds are those of the protocol without a conditions list
  std::size_t nominal = 0;
  for (const auto& s : plan) {
    if (s.key.condition != "nominal") continue;
    const auto& p = plain[nominal++];
    EXPECT_EQ(s.key, p.key);
    EXPECT_EQ(s.episode_seed, p.episode_seed);
  }
  EXPECT_EQ(nominal, plain.size());
}

TEST(Protocol, ShardsPartitionThePlan) {
  const auto plan = plan_episodes(small());
  std::set<std::size_t> seen;
  for (int i = 0; i < 3; ++i) {
    for (const auto& s : shard_of(plan, i, 3)) EXPECT_TRUE(seen.insert(s.plan_index).second);
  }
  EXPECT_EQ(seen.size(), plan.size());
  EXPECT_EQ(parse_shard("2/5"), std::make_pair(2, 5));
  EXPECT_THROW(parse_shard("5/5"), std::invalid_argument);
  EXPECT_THROW(parse_shard("1-4"), std::invalid_argument);
}

std::string planning_error(const Protocol& p, const EpisodeKey& key) {
  return thrown_by([&] { planned_episode(p, key); });
}

// `render --protocol` replays one episode of a run: the planned episode of a key is the plan's
// own (same seed, index and command), and a key the plan does not have is refused by its part.
TEST(Protocol, APlannedEpisodeIsThePlansOwnAndAnUnplannedKeyIsNamed) {
  const Protocol p = small();
  const auto plan = plan_episodes(p);
  for (const std::size_t i : {std::size_t{0}, std::size_t{37}, plan.size() - 1}) {
    const EpisodeSpec s = planned_episode(p, plan[i].key);
    EXPECT_EQ(s.key, plan[i].key);
    EXPECT_EQ(s.plan_index, i);
    EXPECT_EQ(s.episode_seed, plan[i].episode_seed);
  }
  const auto error_for = [&p](const EpisodeKey& k) { return planning_error(p, k); };
  EXPECT_THAT(error_for({"c", "nominal", "stairs", 0, 0, 0, 0}), HasSubstr("no method 'c'; it has 'a', 'b'"));
  EXPECT_THAT(error_for({"a", "lidar_off", "stairs", 0, 0, 0, 0}), HasSubstr("no condition 'lidar_off'"));
  EXPECT_THAT(error_for({"a", "nominal", "slope", 0, 0, 0, 0}), HasSubstr("no terrain 'slope'; it has 'stairs', 'gap'"));
  EXPECT_THAT(error_for({"a", "nominal", "gap", 5, 0, 0, 0}), HasSubstr("no level 5; it has 0, 9"));
  EXPECT_THAT(error_for({"a", "nominal", "gap", 9, 2, 0, 0}), HasSubstr("no training seed 2; expected 0..1"));
  EXPECT_THAT(error_for({"a", "nominal", "gap", 9, 0, 3, 0}), HasSubstr("no environment 3; expected 0..2"));
  EXPECT_THAT(error_for({"a", "nominal", "gap", 9, 0, 0, -1}), HasSubstr("no rollout -1"));
  // a protocol of exact-value settings: its tiles are the settings, at level -1
  const Protocol low = load_protocol("low_obstacles");
  const EpisodeSpec s = planned_episode(low, {"blind", "nominal", "stairs_3cm", -1, 0, 5, 0});
  EXPECT_EQ(s.plan_index, 5u);
  EXPECT_EQ(s.command_vx_mps, low.command_vx_mps);
  EXPECT_THAT(planning_error(low, {"blind", "nominal", "stairs", 0, 0, 0, 0}), HasSubstr("no setting 'stairs'; it has 'stairs_3cm', 'stairs_6cm'"));
}

TEST(Protocol, BadInputIsNamedBeforeAnythingRuns) {
  EXPECT_THAT(error_of("name: x\nterrains: [stairs, lava]\n"), HasSubstr("key 'terrains[1]'"));
  EXPECT_THAT(error_of("name: x\nterrains: [lava]\n"), HasSubstr("lava"));
  EXPECT_THAT(error_of("name: x\nterrains: all\nlevels: [10]\n"),
              HasSubstr("key 'levels[0]': expected a level in 0..9"));
  EXPECT_THAT(error_of("name: x\nterrains: all\nenvz: 3\n"), HasSubstr("key 'envz': unknown key"));
  EXPECT_THAT(error_of("name: x\nterrains: all\nenvs: 0\n"), HasSubstr("key 'envs'"));
  EXPECT_THAT(error_of("name: x\nterrains: all\nconditions: [{name: a, degradation: {dropout: 2}}]\n"),
              HasSubstr("key 'conditions[0].degradation.dropout'"));
  EXPECT_THAT(error_of("name: x\n"), HasSubstr("'terrains' is missing"));
}

TEST(Protocol, ShippedProtocolsLoad) {
  for (const char* name : {"quick", "paper", "levels", "degradation", "ablation", "flat", "easy"}) {
    const Protocol p = load_protocol(name);
    EXPECT_EQ(p.name, name);
    EXPECT_FALSE(p.methods.empty());
  }
  const Protocol paper = load_protocol("paper");
  EXPECT_EQ(paper.episodes_per_method() / paper.terrains.size(), 5000u);  // the paper's n per cell
  EXPECT_THAT([] {
    try {
      load_protocol("nonexistent_protocol");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), HasSubstr("shipped: "));
}

TEST(Protocol, AManifestNamesAShippedProtocolRelativeToTheRepositoryAndAnyOtherAsGiven) {
  // by name, and by a path that walks out of the folder and back in: the same file
  EXPECT_EQ(protocol_file_for_manifest(load_protocol("quick").source), "benchmarks/protocols/quick.yaml");
  EXPECT_EQ(protocol_file_for_manifest(protocols_dir() / ".." / "protocols" / "levels.yaml"),
            "benchmarks/protocols/levels.yaml");
  // a user's own file keeps the path it was given
  EXPECT_EQ(protocol_file_for_manifest("/tmp/mine/quick.yaml"), "/tmp/mine/quick.yaml");
  EXPECT_EQ(protocol_file_for_manifest("mine.yaml"), "mine.yaml");
}

}  // namespace
}  // namespace unipoint
