#pragma once
// The sessions of a training run (learning_curve.h's TrainingSession: one per process that
// trained it, the first and each --resume) as the trainer state keeps them: a JSON array in the
// state's "sessions" field, read back on --resume so the card lists every earlier session too.

#include <cstdint>
#include <string>
#include <vector>

#include "policies/learning_curve.h"

namespace unipoint {

// A JSON array, one object per session, oldest first.
std::string sessions_to_json(const std::vector<TrainingSession>& sessions);

// The inverse; throws std::runtime_error naming the row and the field ("sessions[1]: field
// 'end_iteration' ...") when the text is not such an array.
std::vector<TrainingSession> sessions_from_json(const std::string& json_text);

// The one row a state from before sessions were kept (session 19) gets on its first resume: all
// its iterations, with only what its policy.ckpt says of the build and machine of its last
// checkpoint (empty strings: not known either).
TrainingSession session_before_sessions_were_kept(int iterations, std::int64_t env_steps, double wall_time_s,
                                                  const std::string& last_checkpoint_commit,
                                                  const std::string& last_checkpoint_machine);

}  // namespace unipoint
