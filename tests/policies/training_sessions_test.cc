#include "policies/training_sessions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace unipoint {
namespace {

using ::testing::HasSubstr;

TrainingSession row(int first, int end) {
  TrainingSession s;
  s.first_iteration = first;
  s.end_iteration = end;
  s.env_steps = (end - first) * 6144;
  s.wall_time_s = 43.6 * (end - first);
  s.started_utc = "2026-12-24T05:13:00Z";
  s.began = first == 0 ? "from the seed" : "resumed, episodes replayed exactly";
  s.git_commit = first == 0 ? "557198d" : "e855536";
  s.build_type = "Release, GNU 12.2.0";
  s.machine = "AMD EPYC, 2 cores";
  s.layout = "1 rank x 2 simulation threads, 2 update workers, 1 BLAS thread";
  return s;
}

std::string error_of(const std::string& json) {
  try {
    sessions_from_json(json);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrainingSessions, RoundTripKeepsEveryField) {
  const std::vector<TrainingSession> written{row(0, 119), row(119, 270)};
  const std::vector<TrainingSession> read = sessions_from_json(sessions_to_json(written));
  ASSERT_EQ(read.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read[i].first_iteration, written[i].first_iteration);
    EXPECT_EQ(read[i].end_iteration, written[i].end_iteration);
    EXPECT_EQ(read[i].env_steps, written[i].env_steps);
    EXPECT_DOUBLE_EQ(read[i].wall_time_s, written[i].wall_time_s);
    EXPECT_EQ(read[i].started_utc, written[i].started_utc);
    EXPECT_EQ(read[i].began, written[i].began);
    EXPECT_EQ(read[i].git_commit, written[i].git_commit);
    EXPECT_EQ(read[i].build_type, written[i].build_type);
    EXPECT_EQ(read[i].machine, written[i].machine);
    EXPECT_EQ(read[i].layout, written[i].layout);
  }
  EXPECT_TRUE(sessions_from_json("[]").empty());
}

TEST(TrainingSessions, MalformedRowsNameTheRowAndTheField) {
  EXPECT_THAT(error_of("{\"first_iteration\": 0}"), HasSubstr("expected an array"));
  EXPECT_THAT(error_of("[1, 2"), HasSubstr("not JSON"));
  std::string text = sessions_to_json({row(0, 10), row(10, 20)});
  const std::string no_end = text.substr(0, text.rfind("\"end_iteration\"")) +
                             text.substr(text.find(',', text.rfind("\"end_iteration\"")) + 1);
  EXPECT_THAT(error_of(no_end), HasSubstr("sessions[1]: no field 'end_iteration'"));
  std::string typed = text;
  typed.replace(typed.find("\"env_steps\":61440"), 17, "\"env_steps\":\"many\"");
  EXPECT_THAT(error_of(typed), HasSubstr("sessions[0]: a field of the wrong type"));
  // a session that goes back, or leaves a hole, is not a history of one run
  EXPECT_THAT(error_of(sessions_to_json({row(0, 10), row(12, 20)})),
              HasSubstr("sessions[1]: first_iteration 12 does not continue the previous session's end_iteration 10"));
  EXPECT_THAT(error_of(sessions_to_json({row(10, 5)})), HasSubstr("sessions[0]: expected first_iteration <= end_iteration"));
}

TEST(TrainingSessions, AStateFromBeforeSessionsGetsOneRowNamingItsLastCheckpoint) {
  const TrainingSession s = session_before_sessions_were_kept(119, 731136, 6459.8, "557198d", "AMD EPYC, 2 cores");
  EXPECT_EQ(s.first_iteration, 0);
  EXPECT_EQ(s.end_iteration, 119);
  EXPECT_EQ(s.env_steps, 731136);
  EXPECT_DOUBLE_EQ(s.wall_time_s, 6459.8);
  EXPECT_EQ(s.git_commit, "last checkpoint by 557198d");
  EXPECT_EQ(s.machine, "last checkpoint on AMD EPYC, 2 cores");
  EXPECT_THAT(s.began, HasSubstr("not recorded"));
  EXPECT_TRUE(s.started_utc.empty());  // the card prints "not recorded"
  const TrainingSession unknown = session_before_sessions_were_kept(3, 10, 1.0, "", "");
  EXPECT_TRUE(unknown.git_commit.empty());
  EXPECT_TRUE(unknown.machine.empty());
  // the row resumes like any other
  EXPECT_EQ(sessions_from_json(sessions_to_json({s, row(119, 270)})).size(), 2u);
}

}  // namespace
}  // namespace unipoint
