#include "benchmarks/episode.h"

#include <stdexcept>

namespace unipoint {

const char* to_string(EpisodeEnd outcome) {
  switch (outcome) {
    case EpisodeEnd::kSuccess: return "success";
    case EpisodeEnd::kFall: return "fall";
    case EpisodeEnd::kTimeout: return "timeout";
    case EpisodeEnd::kPolicyFault: return "policy_fault";
    case EpisodeEnd::kSimFault: return "sim_fault";
  }
  return "unknown";
}

EpisodeEnd outcome_from_string(const std::string& text) {
  for (auto o : {EpisodeEnd::kSuccess, EpisodeEnd::kFall, EpisodeEnd::kTimeout,
                 EpisodeEnd::kPolicyFault, EpisodeEnd::kSimFault}) {
    if (text == to_string(o)) return o;
  }
  throw std::invalid_argument("expected an outcome (success, fall, timeout, policy_fault, "
                              "sim_fault), got '" + text + "'");
}

}  // namespace unipoint
