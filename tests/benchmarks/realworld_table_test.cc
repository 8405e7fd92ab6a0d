#include "benchmarks/realworld_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "benchmarks/report.h"

namespace unipoint {
namespace {

using ::testing::HasSubstr;

// `k` successes, then `fails` falls, then `faults` simulation faults on one setting.
void add(std::vector<EpisodeRecord>* out, const std::string& method, const std::string& condition,
         const std::string& setting, int k, int fails, int faults = 0) {
  int env = 0;
  const auto push = [&](EpisodeEnd e) {
    EpisodeRecord r;
    r.key = EpisodeKey{method, condition, setting, -1, 0, env++, 0};
    r.outcome = e;
    out->push_back(r);
  };
  for (int i = 0; i < k; ++i) push(EpisodeEnd::kSuccess);
  for (int i = 0; i < fails; ++i) push(EpisodeEnd::kFall);
  for (int i = 0; i < faults; ++i) push(EpisodeEnd::kSimFault);
}

TEST(RealworldTable, RowsSettingsColumnsMethodsWithThePapersRealRobotCountsBeside) {
  std::vector<EpisodeRecord> r;
  add(&r, "blind", "nominal", "stairs_20cm", 3, 17);
  add(&r, "blind", "nominal", "backward_stairs_20cm", 0, 20);
  add(&r, "unipoint", "nominal", "stairs_20cm", 17, 2, 1);  // the fault is not in n
  add(&r, "unipoint", "nominal", "backward_stairs_20cm", 11, 9);
  add(&r, "unipoint", "nominal", "platform_70cm", 20, 0);
  add(&r, "unipoint", "lidar_covered", "platform_40cm", 5, 15);
  // an ordinary level episode is no setting and stays out of the table
  EpisodeRecord level;
  level.key = EpisodeKey{"unipoint", "nominal", "stairs", 9, 0, 0, 0};
  r.push_back(level);

  EXPECT_TRUE(has_exact_settings(r));
  EXPECT_EQ(realworld_csv(r),
            "setting,condition,paper_row,blind,blind_paper_real_robot,unipoint,"
            "unipoint_paper_real_robot,elevation_map_paper_real_robot\n"
            // paper row order, nominal first; the paper has no blind column on the platform
            "stairs_20cm,nominal,stairs: 20 cm steps,3/20,12/20,17/19,19/20,20/20\n"
            "platform_70cm,nominal,platform: 70 cm,,,20/20,18/20,9/20\n"
            "backward_stairs_20cm,nominal,backward_stairs: same as stairs,0/20,0/20,11/20,18/20,\n"
            // the paper shows the occlusion test but does not count it
            "platform_40cm,lidar_covered,,,,5/20,,\n");
  EXPECT_EQ(paper_real_world_row("gap_100cm"), "gap,100 cm");
  EXPECT_EQ(paper_real_world_row("platform_40cm"), "");
}

TEST(RealworldTable, ReportSaysPlainlyThePapersCountsAreFromAPhysicalRobot) {
  std::vector<EpisodeRecord> r;
  add(&r, "unipoint", "nominal", "gap_50cm", 4, 16);
  const std::string md = format_report("realworld", "", {}, r);
  EXPECT_THAT(md, HasSubstr("The paper's counts (columns ending in `_paper_real_robot`) are from "
                            "a physical robot"));
  EXPECT_THAT(md, HasSubstr("Ours are from this simulator"));
  EXPECT_THAT(md, HasSubstr("| gap_50cm | nominal | gap: 50 cm | 4/20 | 18/20 | — | 16/20 |"));
  // runs without settings keep their report as it was
  std::vector<EpisodeRecord> levels;
  EpisodeRecord l;
  l.key = EpisodeKey{"unipoint", "nominal", "gap", 9, 0, 0, 0};
  levels.push_back(l);
  EXPECT_FALSE(has_exact_settings(levels));
  EXPECT_THAT(format_report("paper", "", {}, levels), ::testing::Not(HasSubstr("physical robot")));
}

}  // namespace
}  // namespace unipoint
