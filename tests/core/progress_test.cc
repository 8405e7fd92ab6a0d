#include "core/progress.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

namespace unipoint {
namespace {

using ::testing::HasSubstr;

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Progress, PlainModePrintsAtMostOneLinePerInterval) {
  double now = 0.0;
  std::ostringstream out;
  ProgressReporter p("episodes", 100, out, ProgressMode::kPlain, 10.0, [&] { return now; });
  for (int i = 0; i < 100; ++i) {
    now += 1.0;  // one episode per second: lines at 10 s, 20 s, ..., 100 s
    p.advance();
  }
  p.finish();
  const std::string s = out.str();
  EXPECT_EQ(count_lines(s), 11);  // 10 periodic + final
  EXPECT_THAT(s, HasSubstr("episodes 100/100 (100%) 1.0/s elapsed 1m40s\n"));
  EXPECT_THAT(s, HasSubstr("episodes 50/100 (50%) 1.0/s elapsed 50s left 50s"));
  EXPECT_EQ(s.find('\r'), std::string::npos) << "no carriage returns outside a terminal";
}

TEST(Progress, BarModeRedrawsInPlace) {
  double now = 0.0;
  std::ostringstream out;
  ProgressReporter p("train", 4, out, ProgressMode::kBar, 10.0, [&] { return now; });
  for (int i = 0; i < 4; ++i) {
    now += 1.0;
    p.advance();
  }
  p.set_status("reward 1.5");
  p.finish();
  const std::string s = out.str();
  EXPECT_THAT(s, HasSubstr("\r"));
  EXPECT_THAT(s, HasSubstr("[##############################] 4/4"));
  EXPECT_THAT(s, HasSubstr("| reward 1.5"));
  EXPECT_EQ(count_lines(s), 1);
}

TEST(Progress, FinishIsIdempotentAndSilentPrintsNothing) {
  std::ostringstream out;
  ProgressReporter p("x", 2, out, ProgressMode::kSilent);
  p.advance(2);
  p.finish();
  p.finish();
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(p.done(), 2u);
}

TEST(Progress, CiEnvironmentForcesPlainLines) {
  ::setenv("CI", "true", 1);
  EXPECT_EQ(ProgressReporter::detect_mode(), ProgressMode::kPlain);
  ::unsetenv("CI");
}

TEST(Progress, FormatDuration) {
  EXPECT_EQ(format_duration(42.4), "42s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(-1), "?");
}

}  // namespace
}  // namespace unipoint
