#include "benchmarks/report_plots.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "benchmarks/report.h"
#include "core/atomic_file.h"

namespace unipoint {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// `k` of `n` successes of one method on one (condition, terrain, level).
void add(std::vector<EpisodeRecord>* out, const std::string& method, const std::string& condition,
         const std::string& terrain, int level, int k, int n) {
  for (int i = 0; i < n; ++i) {
    EpisodeRecord r;
    r.key = EpisodeKey{method, condition, terrain, level, 0, i, 0};
    r.outcome = i < k ? EpisodeEnd::kSuccess : EpisodeEnd::kTimeout;
    out->push_back(r);
  }
}

TEST(ReportPlots, SuccessByLevelHasAPanelPerTerrainAndAPointPerMethodAndLevel) {
  std::vector<EpisodeRecord> r;
  add(&r, "blind", "nominal", "stairs", 0, 4, 4);
  add(&r, "blind", "nominal", "stairs", 9, 1, 4);
  add(&r, "unipoint", "nominal", "stairs", 0, 2, 4);
  add(&r, "unipoint", "nominal", "stairs", 9, 0, 4);
  add(&r, "unipoint", "nominal", "gap", 9, 3, 4);
  const auto plots = report_plots(r);
  ASSERT_EQ(plots.size(), 1u) << "one condition: no degradation figure";
  EXPECT_EQ(plots[0].file, "success_by_level.svg");
  const std::string svg = success_by_level_svg(r);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(svg, success_by_level_svg(r)) << "the same records give the same bytes";
  EXPECT_THAT(svg, HasSubstr(">stairs</text>"));
  EXPECT_THAT(svg, HasSubstr(">gap</text>"));
  EXPECT_EQ(count(svg, "<circle"), 5u) << "one point per (method, terrain, level) with episodes";
  EXPECT_THAT(svg, HasSubstr("<title>blind: 25.0% ["));
  EXPECT_THAT(svg, HasSubstr("<title>unipoint: 75.0% ["));
  EXPECT_THAT(svg, HasSubstr("<title>blind: 100.0% [51.0, 100.0]</title>"))
      << "Wilson 95% interval of 4/4";
}

TEST(ReportPlots, DegradationPoolsTheFourTerrainsPerConditionInLossOrder) {
  std::vector<EpisodeRecord> r;
  for (const char* c : {"nominal", "point_loss_4.5", "point_loss_10", "lidar_off"}) {
    add(&r, "unipoint", c, "stairs", 9, 2, 4);
    add(&r, "unipoint", c, "beam", 9, 1, 4);
    add(&r, "unipoint", c, "gap", 9, 0, 4);  // not one of the four: left out, as in the CSV
  }
  const auto plots = report_plots(r);
  ASSERT_EQ(plots.size(), 1u) << "one level: no level figure";
  EXPECT_EQ(plots[0].file, "degradation.svg");
  const std::string svg = degradation_svg(r);
  EXPECT_EQ(count(svg, "<circle"), 4u);
  EXPECT_THAT(svg, HasSubstr("<title>unipoint: 37.5% ["));  // 3 of 8 pooled
  EXPECT_THAT(svg, HasSubstr("beam + stairs (pooled)"));
  const auto at = [&](const std::string& label) { return svg.find(">" + label + "</text>"); };
  EXPECT_LT(at("nominal"), at("point_loss_4.5"));
  EXPECT_LT(at("point_loss_4.5"), at("point_loss_10")) << "by loss, not by name";
  EXPECT_LT(at("point_loss_10"), at("lidar_off"));
}

TEST(ReportPlots, TheReportShowsTheFiguresItWrites) {
  const auto dir = std::filesystem::temp_directory_path() / "unipoint_report_plots_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<EpisodeRecord> r;
  add(&r, "blind", "nominal", "stairs", 0, 1, 2);
  add(&r, "blind", "nominal", "stairs", 4, 1, 2);
  add(&r, "blind", "lidar_off", "stairs", 4, 0, 2);
  write_report(dir, "t", "", {}, r);
  const std::string md = read_file(dir / "report.md");
  EXPECT_THAT(md, HasSubstr("](success_by_level.svg)"));
  EXPECT_THAT(md, HasSubstr("](degradation.svg)"));
  EXPECT_EQ(read_file(dir / "success_by_level.svg"), success_by_level_svg(r));
  EXPECT_EQ(read_file(dir / "degradation.svg"), degradation_svg(r));
  // a one-cell run has nothing to plot and its report names no figure
  std::vector<EpisodeRecord> one;
  add(&one, "blind", "nominal", "stairs", 9, 1, 2);
  EXPECT_TRUE(report_plots(one).empty());
  EXPECT_THAT(format_report("t", "", {}, one), Not(HasSubstr(".svg")));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace unipoint
