#include "policies/learning_curve.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"

namespace unipoint {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("unipoint_learning_curve_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Iterations with no finished episode (1, 4), one with a single short episode (2), one with
// three (3) and one whose episodes had no forward command (5: success_rate nan).
constexpr const char* kLog =
    "iteration,env_steps,episodes,mean_episode_return,mean_episode_length_s,success_rate,"
    "fall_rate,mean_level,train_steps_per_s\n"
    "1,100,0,nan,nan,nan,nan,0,1000\n"
    "2,200,1,10,2,0,1,1,1000\n"
    "3,300,3,2,6,1,0,2,2000\n"
    "4,400,0,nan,nan,nan,nan,3,2000\n"
    "5,500,2,4,4,nan,0,4,1500\n";

TEST(TrainingCard, EpisodeFiguresAreWeightedByEpisodesAndSkipIterationsWithout) {
  const auto dir = fresh_dir("card");
  write_file_atomic(dir / "log.csv", kLog);
  TrainingCard card;
  card.policy = "blind";
  write_training_card(dir, card);
  const std::string md = read_file(dir / "training_card.md");
  // return (10*1 + 2*3 + 4*2) / 6; a plain mean over the iterations would say 5.333
  EXPECT_THAT(md, HasSubstr("| mean_episode_return (episodes of the last 5 iterations) | "
                            "4.000 |"));
  // length (2 + 18 + 8) / 6; plain 4.000
  EXPECT_THAT(md, HasSubstr("| mean_episode_length_s (episodes of the last 5 iterations) | "
                            "4.667 |"));
  // success 3 / 4 (iteration 5 has none to count); plain 0.500
  EXPECT_THAT(md, HasSubstr("| success_rate (episodes of the last 5 iterations) | "
                            "0.750 |"));
  // falls 1 / 6; plain 0.333
  EXPECT_THAT(md, HasSubstr("| fall_rate (episodes of the last 5 iterations) | "
                            "0.167 |"));
  EXPECT_THAT(md, HasSubstr("| episodes ended in the last 5 iterations | 6 |"));
  // per-iteration figures stay plain means, over every iteration
  EXPECT_THAT(md, HasSubstr("| mean_level (mean of the last 5 iterations) | 2.000 |"));
  EXPECT_THAT(md, HasSubstr("| train_steps_per_s (mean of the last 5 iterations) | 1500.000 |"));
  EXPECT_THAT(md, HasSubstr("weighted by its `episodes`"));
  EXPECT_THAT(md, HasSubstr("iterations without a finished episode skipped"));
}

TEST(TrainingCard, NoFinishedEpisodeSaysSo) {
  const auto dir = fresh_dir("card_none");
  write_file_atomic(dir / "log.csv",
                    "iteration,env_steps,episodes,mean_episode_return,mean_episode_length_s,"
                    "success_rate,fall_rate,mean_level,train_steps_per_s\n"
                    "1,100,0,nan,nan,nan,nan,0,1000\n");
  write_training_card(dir, TrainingCard{});
  const std::string md = read_file(dir / "training_card.md");
  EXPECT_THAT(md, HasSubstr("| mean_episode_return (episodes of the last 1 iterations) | "
                            "n/a (no episode ended) |"));
  EXPECT_THAT(md, HasSubstr("| episodes ended in the last 1 iterations | 0 |"));
  EXPECT_THAT(md, Not(HasSubstr("| nan |")));
  EXPECT_THAT(md, Not(HasSubstr("training grid's own levels"))) << "the paper's levels say nothing";
}

// A run on a grid with its own level 0 says so beside its level histogram, parameter by
// parameter with the paper's value, in the table's order.
TEST(TrainingCard, OwnLevelZeroIsNamedBesideTheLevels) {
  const auto dir = fresh_dir("card_level0");
  write_file_atomic(dir / "log.csv",
                    "iteration,env_steps,episodes,mean_episode_return,mean_episode_length_s,"
                    "success_rate,fall_rate,mean_level,train_steps_per_s\n"
                    "1,100,0,nan,nan,nan,nan,0,1000\n");
  TrainingCard card;
  card.level0_values = {{"barrier_height", 0.05}, {"step_height", 0.03}};
  write_training_card(dir, card);
  const std::string md = read_file(dir / "training_card.md");
  EXPECT_THAT(md, HasSubstr("training grid's own levels (`curriculum.level0_values`, not the paper's): level 0 of "
                            "step_height 0.03 (the paper's 0.1), barrier_height 0.05 (the paper's 0.25), each "
                            "rising uniformly to the paper's level 9"));
}

// A run with terrain weights says how many environments each type had per cycle; an equal grid
// says nothing.
TEST(TrainingCard, TerrainWeightsAreNamedBesideTheLevels) {
  const auto dir = fresh_dir("card_weights");
  write_file_atomic(dir / "log.csv",
                    "iteration,env_steps,episodes,mean_episode_return,mean_episode_length_s,"
                    "success_rate,fall_rate,mean_level,train_steps_per_s\n"
                    "1,100,0,nan,nan,nan,nan,0,1000\n");
  TrainingCard card;
  write_training_card(dir, card);
  EXPECT_THAT(read_file(dir / "training_card.md"), Not(HasSubstr("terrain_weights")));
  card.terrain_weights = {3, 1, 1, 1, 1, 1, 1, 0};
  write_training_card(dir, card);
  EXPECT_THAT(read_file(dir / "training_card.md"),
              HasSubstr("`curriculum.terrain_weights` gives stairs 3, platform 1, gap 1, slope 1, "
                        "discrete 1, beam 1, stones 1, barrier 0 environments per cycle"));
}

TEST(TrainingCard, SessionsTableSaysWhatEachSessionTrainedAndWhatIsNotKnown) {
  const auto dir = fresh_dir("card_sessions");
  write_file_atomic(dir / "log.csv", kLog);
  TrainingCard card;
  write_training_card(dir, card);
  EXPECT_THAT(read_file(dir / "training_card.md"), Not(HasSubstr("## Sessions")));  // none: no table
  TrainingSession old_state;  // from before sessions were kept: no start time, no layout
  old_state.end_iteration = 3;
  old_state.env_steps = 300;
  old_state.wall_time_s = 1.5;
  old_state.began = "not recorded";
  TrainingSession resumed;
  resumed.first_iteration = 3;
  resumed.end_iteration = 5;
  resumed.env_steps = 200;
  resumed.wall_time_s = 0.5;
  resumed.started_utc = "2026-12-24T05:13:00Z";
  resumed.began = "resumed, episodes replayed exactly";
  resumed.git_commit = "e1639cc";
  resumed.build_type = "Release, GNU 12.2.0";
  resumed.machine = "AMD EPYC, 2 cores";
  resumed.layout = "1 rank x 2 simulation threads, 2 update workers, 1 BLAS thread";
  TrainingSession stopped_at_once = resumed;  // interrupted before its first iteration ended
  stopped_at_once.first_iteration = stopped_at_once.end_iteration = 5;
  stopped_at_once.env_steps = 0;
  stopped_at_once.wall_time_s = 0;
  card.sessions = {old_state, resumed, stopped_at_once};
  write_training_card(dir, card);
  const std::string md = read_file(dir / "training_card.md");
  EXPECT_THAT(md, HasSubstr("| 0-2 | 300 | 0.00 h | 200 | not recorded | not recorded | not recorded | not recorded | "
                            "not recorded | not recorded |"));
  EXPECT_THAT(md, HasSubstr("| 3-4 | 200 | 0.00 h | 400 | 2026-12-24T05:13:00Z | resumed, episodes replayed exactly | "
                            "e1639cc | Release, GNU 12.2.0 | AMD EPYC, 2 cores | 1 rank x 2 simulation threads, 2 "
                            "update workers, 1 BLAS thread |"));
  EXPECT_THAT(md, HasSubstr("| none (at 5) | 0 | 0.00 h | n/a |"));
}

struct Decoded {
  png_uint_32 width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::uint32_t at(int x, int y) const {
    const std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
    return std::uint32_t{p[0]} << 16 | std::uint32_t{p[1]} << 8 | p[2];
  }
  // Whether `colour` is within `r` pixels of (x, y).
  bool near(int x, int y, std::uint32_t colour, int r = 1) const {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (at(x + dx, y + dy) == colour) return true;
    return false;
  }
};

// Decodes with libpng's own reader (not our writer's code).
Decoded read_png_rgb(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << path << ": " << image.message;
    return {};
  }
  image.format = PNG_FORMAT_RGB;
  Decoded d{image.width, image.height, std::vector<std::uint8_t>(PNG_IMAGE_SIZE(image))};
  if (!png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr)) {
    ADD_FAILURE() << path << ": " << image.message;
    return {};
  }
  return d;
}

TEST(LearningCurve, PngDecodesWithThePanelsAndTheCurves) {
  const auto dir = fresh_dir("png");
  write_file_atomic(dir / "log.csv", kLog);
  write_learning_curve(dir / "log.csv", dir / "learning_curve.svg");
  EXPECT_THAT(read_file(dir / "learning_curve.svg"), HasSubstr("<polyline"));
  ASSERT_TRUE(std::filesystem::exists(dir / "learning_curve.png"));
  const Decoded png = read_png_rgb(dir / "learning_curve.png");
  ASSERT_EQ(png.width, 640u);
  ASSERT_EQ(png.height, 550u);
  constexpr std::uint32_t kWhite = 0xffffff, kFrame = 0x999999, kCurve = 0x1f77b4;
  // panels: left 60, width 560, tops 20/190/360, height 140; x = 60 + 560 * env_steps / 500
  auto px = [](double steps) { return static_cast<int>(60 + 560 * steps / 500); };
  // return panel (y 2..10): the segment from (200, 10) to (300, 2) passes its middle
  EXPECT_TRUE(png.near((px(200) + px(300)) / 2, 20 + 70, kCurve));
  // and (500, 4) sits at 3/4 of the panel's height
  EXPECT_TRUE(png.near(px(500), 20 + 105, kCurve));
  // nothing before the first finite value (iteration 1 has none)
  EXPECT_EQ(png.at(px(100), 20 + 70), kWhite);
  // success panel (y 0..1): from (200, 0) to (300, 1)
  EXPECT_TRUE(png.near((px(200) + px(300)) / 2, 190 + 70, kCurve));
  // level panel (y 0..4, every iteration): (300, 2) in the middle
  EXPECT_TRUE(png.near(px(300), 360 + 70, kCurve));
  EXPECT_TRUE(png.near(px(100), 360 + 140, kCurve));
  // frames, and background off the curves
  EXPECT_EQ(png.at(60, 50), kFrame);
  EXPECT_EQ(png.at(620, 400), kFrame);
  EXPECT_EQ(png.at(30, 100), kWhite);
  EXPECT_EQ(png.at(px(450), 190 + 20), kWhite);
  // every panel has curve pixels
  for (int top : {20, 190, 360}) {
    int curve = 0;
    for (int y = top; y <= top + 141; ++y)
      for (int x = 0; x < 640; ++x) curve += png.at(x, y) == kCurve;
    EXPECT_GT(curve, 100) << "panel at y " << top;
  }
}

}  // namespace
}  // namespace unipoint
