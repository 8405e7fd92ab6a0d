#include "policies/policy.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "policies/network_policy.h"
#include "policies/plugin_policy.h"

namespace unipoint {

std::string_view policy_status_name(PolicyStatus s) {
  switch (s) {
    case PolicyStatus::kOk: return "ok";
    case PolicyStatus::kNonFinite: return "non_finite";
    case PolicyStatus::kWrongShape: return "wrong_shape";
    case PolicyStatus::kCrashed: return "crashed";
    case PolicyStatus::kTimeout: return "timeout";
    case PolicyStatus::kError: return "error";
  }
  return "unknown";
}

PolicyResult check_actions(const FloatTensor& actions, int batch, int action_dim,
                           const std::string& policy_name) {
  const std::int64_t want = static_cast<std::int64_t>(batch) * action_dim;
  const bool shape_ok = actions.shape.size() == 2 && actions.shape[0] == batch &&
                        actions.shape[1] == action_dim &&
                        static_cast<std::int64_t>(actions.data.size()) == want;
  if (!shape_ok)
    return {PolicyStatus::kWrongShape, "policy '" + policy_name + "': returned actions " +
                                           actions.shape_string() + " (" +
                                           std::to_string(actions.data.size()) + " floats), expected [" +
                                           std::to_string(batch) + ", " +
                                           std::to_string(action_dim) + "]"};
  for (std::size_t i = 0; i < actions.data.size(); ++i) {
    if (!std::isfinite(actions.data[i]))
      return {PolicyStatus::kNonFinite,
              "policy '" + policy_name + "': action " + std::to_string(i % action_dim) +
                  " of environment " + std::to_string(i / action_dim) + " is " +
                  (std::isnan(actions.data[i]) ? "NaN" : "infinite")};
  }
  return {};
}

namespace {

bool has_suffix(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

void require_file(const std::string& path, const std::string& what) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(what + " '" + path + "': no such file");
}

}  // namespace

std::unique_ptr<Policy> open_policy(const std::string& spec, std::uint64_t seed) {
  auto strip = [&](const std::string& prefix) { return spec.substr(prefix.size()); };
  if (is_network_kind_name(spec)) {
    NetworkConfig config;
    config.kind = network_kind_from_name(spec);
    return std::make_unique<NetworkPolicy>(config, seed);
  }
  if (spec.rfind("process:", 0) == 0) {
    std::vector<std::string> argv = split_words(strip("process:"));
    if (argv.empty()) throw std::runtime_error("policy 'process:': no command given");
    return open_process_policy(argv);
  }
  std::string path = spec, kind;
  for (const char* prefix : {"ckpt:", "torchscript:", "plugin:"}) {
    if (spec.rfind(prefix, 0) == 0) {
      kind = prefix;
      path = strip(prefix);
    }
  }
  std::string config;
  if (kind == "plugin:" || (kind.empty() && path.find(".so") != std::string::npos)) {
    const auto q = path.find('?');
    if (q != std::string::npos) {
      config = path.substr(q + 1);
      path.resize(q);
    }
    if (kind.empty() && has_suffix(path, ".so")) kind = "plugin:";
  }
  if (kind.empty()) {
    if (has_suffix(path, ".ckpt")) kind = "ckpt:";
    else if (has_suffix(path, ".pt") || has_suffix(path, ".ts")) kind = "torchscript:";
    else if (has_suffix(path, ".py")) {
      require_file(path, "process plug-in");
      return open_process_policy({"python3", path});
    } else {
      std::string names;
      for (const auto& k : network_kinds()) names += (names.empty() ? "" : ", ") + std::string(k.name);
      throw std::runtime_error("policy '" + spec + "': expected a network name (" + names +
                               "), a checkpoint (*.ckpt), a TorchScript file (*.pt), a plug-in "
                               "library (*.so), a Python process plug-in (*.py), or "
                               "process:COMMAND");
    }
  }
  if (kind == "ckpt:") {
    require_file(path, "checkpoint");
    return NetworkPolicy::load_checkpoint(path);
  }
  if (kind == "torchscript:") {
    require_file(path, "TorchScript file");
    return open_torchscript_policy(path);
  }
  require_file(path, "plug-in library");
  return open_plugin_policy(path, config);
}

}  // namespace unipoint
