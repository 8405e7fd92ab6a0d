#include "benchmarks/episode.h"

#include <stdexcept>

namespace unipoint {

const char* to_string(EpisodeOutcome outcome) {
  switch (outcome) {
    case EpisodeOutcome::kSuccess: return "success";
    case EpisodeOutcome::kFall: return "fall";
    case EpisodeOutcome::kTimeout: return "timeout";
    case EpisodeOutcome::kPolicyFault: return "policy_fault";
    case EpisodeOutcome::kSimFault: return "sim_fault";
  }
  return "unknown";
}

EpisodeOutcome outcome_from_string(const std::string& text) {
  for (auto o : {EpisodeOutcome::kSuccess, EpisodeOutcome::kFall, EpisodeOutcome::kTimeout,
                 EpisodeOutcome::kPolicyFault, EpisodeOutcome::kSimFault}) {
    if (text == to_string(o)) return o;
  }
  throw std::invalid_argument("expected an outcome (success, fall, timeout, policy_fault, "
                              "sim_fault), got '" + text + "'");
}

}  // namespace unipoint
