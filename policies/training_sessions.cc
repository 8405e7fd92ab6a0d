#include "policies/training_sessions.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace unipoint {

std::string sessions_to_json(const std::vector<TrainingSession>& sessions) {
  nlohmann::json rows = nlohmann::json::array();
  for (const TrainingSession& s : sessions)
    rows.push_back({{"first_iteration", s.first_iteration}, {"end_iteration", s.end_iteration},
                    {"env_steps", s.env_steps}, {"wall_time_s", s.wall_time_s},
                    {"started_utc", s.started_utc}, {"began", s.began}, {"git_commit", s.git_commit},
                    {"build_type", s.build_type}, {"machine", s.machine}, {"layout", s.layout}});
  return rows.dump();
}

std::vector<TrainingSession> sessions_from_json(const std::string& json_text) {
  nlohmann::json rows;
  try {
    rows = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("sessions: not JSON (") + e.what() + ")");
  }
  if (!rows.is_array()) throw std::runtime_error("sessions: expected an array of sessions, got " + rows.dump());
  std::vector<TrainingSession> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::json& r = rows[i];
    const std::string where = "sessions[" + std::to_string(i) + "]";
    auto field = [&](const char* key) -> const nlohmann::json& {
      if (!r.is_object() || !r.contains(key))
        throw std::runtime_error(where + ": no field '" + key + "'");
      return r.at(key);
    };
    TrainingSession s;
    try {
      s.first_iteration = field("first_iteration").get<int>();
      s.end_iteration = field("end_iteration").get<int>();
      s.env_steps = field("env_steps").get<std::int64_t>();
      s.wall_time_s = field("wall_time_s").get<double>();
      s.started_utc = field("started_utc").get<std::string>();
      s.began = field("began").get<std::string>();
      s.git_commit = field("git_commit").get<std::string>();
      s.build_type = field("build_type").get<std::string>();
      s.machine = field("machine").get<std::string>();
      s.layout = field("layout").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(where + ": a field of the wrong type (" + e.what() + ")");
    }
    if (s.end_iteration < s.first_iteration || s.env_steps < 0 || s.wall_time_s < 0)
      throw std::runtime_error(where + ": expected first_iteration <= end_iteration and non-negative "
                               "env_steps and wall_time_s, got " + r.dump());
    if (!out.empty() && s.first_iteration != out.back().end_iteration)
      throw std::runtime_error(where + ": first_iteration " + std::to_string(s.first_iteration) +
                               " does not continue the previous session's end_iteration " +
                               std::to_string(out.back().end_iteration));
    out.push_back(std::move(s));
  }
  return out;
}

TrainingSession session_before_sessions_were_kept(int iterations, std::int64_t env_steps, double wall_time_s,
                                                  const std::string& last_checkpoint_commit,
                                                  const std::string& last_checkpoint_machine) {
  TrainingSession s;
  s.first_iteration = 0;
  s.end_iteration = iterations;
  s.env_steps = env_steps;
  s.wall_time_s = wall_time_s;
  s.began = "not recorded (a state from before sessions were kept)";
  if (!last_checkpoint_commit.empty()) s.git_commit = "last checkpoint by " + last_checkpoint_commit;
  if (!last_checkpoint_machine.empty()) s.machine = "last checkpoint on " + last_checkpoint_machine;
  return s;
}

}  // namespace unipoint
