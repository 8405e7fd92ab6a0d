#include "benchmarks/protocol.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "core/random_stream.h"
#include "terrains/terrain_types.h"

namespace unipoint {
namespace {

// FNV-1a: a stable hash of names for seeding (std::hash is not stable across libraries)
std::uint64_t stable_hash(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::vector<std::string> read_terrains(const ConfigNode& node) {
  std::vector<std::string> names;
  if (node.is_scalar() && node.as<std::string>() == "all") {
    for (TerrainType t : kAllTerrainTypes) names.emplace_back(terrain_type_name(t));
    return names;
  }
  for (const ConfigNode& e : node.elements()) {
    const std::string name = e.as<std::string>();
    try {
      parse_terrain_type(name);
    } catch (const std::runtime_error& err) {
      e.fail(err.what());
    }
    names.push_back(name);
  }
  if (names.empty()) node.fail("expected at least one terrain");
  return names;
}

std::vector<int> read_levels(const ConfigNode& node) {
  std::vector<int> levels;
  if (node.is_scalar() && node.as<std::string>() == "all") {
    for (int l = 0; l < kNumLevels; ++l) levels.push_back(l);
    return levels;
  }
  for (const ConfigNode& e : node.elements()) {
    const int l = e.as<int>();
    if (l < 0 || l >= kNumLevels) e.fail("expected a level in 0..9");
    levels.push_back(l);
  }
  if (levels.empty()) node.fail("expected at least one level");
  return levels;
}

std::vector<EvalCondition> read_conditions(const ConfigNode& node) {
  std::vector<EvalCondition> out;
  std::set<std::string> names;
  for (const ConfigNode& e : node.elements()) {
    MapReader r(e);
    EvalCondition c;
    c.name = r.require<std::string>("name");
    if (auto d = r.child("degradation")) {
      c.degradation = read_degradation_config(*d);
      c.degradation_set = true;
    }
    r.finish();
    if (!names.insert(c.name).second) e.fail("duplicate condition name '" + c.name + "'");
    out.push_back(c);
  }
  if (out.empty()) node.fail("expected at least one condition");
  return out;
}

}  // namespace

std::size_t Protocol::episodes_per_method() const {
  const std::size_t tiles = settings.empty() ? terrains.size() * levels.size() : settings.size();
  return conditions.size() * tiles *
         static_cast<std::size_t>(training_seeds) * static_cast<std::size_t>(envs) *
         static_cast<std::size_t>(rollouts);
}

std::filesystem::path protocols_dir() {
  return std::filesystem::path(UNIPOINT_PROTOCOLS_DIR);
}

std::string protocol_file_for_manifest(const std::filesystem::path& source) {
  std::error_code ec;
  const auto file = std::filesystem::weakly_canonical(source, ec);
  const auto shipped = std::filesystem::weakly_canonical(protocols_dir(), ec);
  if (!ec && file.parent_path() == shipped) {
    return (std::filesystem::path("benchmarks") / "protocols" / file.filename()).string();
  }
  return source.string();
}

Protocol load_protocol(const std::string& name_or_path) {
  std::filesystem::path path(name_or_path);
  if (!std::filesystem::exists(path)) {
    const auto shipped = protocols_dir() / (name_or_path + ".yaml");
    if (name_or_path.find('/') == std::string::npos && std::filesystem::exists(shipped)) {
      path = shipped;
    } else {
      std::string known;
      if (std::filesystem::is_directory(protocols_dir())) {
        for (const auto& f : std::filesystem::directory_iterator(protocols_dir())) {
          if (f.path().extension() == ".yaml") {
            known += (known.empty() ? "" : ", ") + f.path().stem().string();
          }
        }
      }
      throw std::runtime_error("protocol '" + name_or_path +
                               "': no such file and no shipped protocol of that name (shipped: " +
                               known + ")");
    }
  }
  Protocol p = read_protocol(ConfigNode::load_file(path));
  p.source = path;
  return p;
}

Protocol read_protocol(const ConfigNode& root) {
  Protocol p;
  MapReader r(root);
  p.name = r.require<std::string>("name");
  r.read("description", &p.description);
  r.read("run_seed", &p.run_seed);
  if (auto m = r.child("methods")) {
    std::set<std::string> seen;
    for (const ConfigNode& e : m->elements()) {
      MethodSpec ms;
      if (e.is_scalar()) {
        ms.name = ms.spec = e.as<std::string>();
      } else {
        MapReader mr(e);
        ms.name = mr.require<std::string>("name");
        ms.spec = ms.name;
        mr.read("policy", &ms.spec);
        mr.finish();
      }
      if (!seen.insert(ms.name).second) e.fail("duplicate method '" + ms.name + "'");
      p.methods.push_back(ms);
    }
  }
  if (auto s = r.child("settings")) {
    // exact-value tiles replace the terrain x level grid
    if (r.has("terrains") || r.has("levels")) {
      root.fail("give either 'settings' (exact-value tiles) or 'terrains'/'levels', not both");
    }
    std::set<std::string> names;
    for (const ConfigNode& e : s->elements()) {
      ExactSetting setting = read_exact_setting(e);
      if (!names.insert(setting.name).second) e.fail("duplicate setting '" + setting.name + "'");
      p.settings.push_back(std::move(setting));
    }
    if (p.settings.empty()) s->fail("expected at least one setting");
    for (const ExactSetting& setting : p.settings) p.terrains.push_back(setting.name);
    p.levels = {-1};
  } else {
    const auto terrains = r.child("terrains");
    if (!terrains) {
      root.fail("required key 'terrains' is missing (a list of terrain names or 'all'; or "
                "'settings' for exact-value tiles)");
    }
    p.terrains = read_terrains(*terrains);
    if (auto l = r.child("levels")) {
      p.levels = read_levels(*l);
    } else {
      p.levels = {kNumLevels - 1};  // the paper's table: the hardest level
    }
  }
  if (auto c = r.child("conditions")) {
    p.conditions = read_conditions(*c);
  } else {
    p.conditions = {EvalCondition{}};
  }
  r.read("training_seeds", &p.training_seeds);
  r.read("envs", &p.envs);
  r.read("rollouts", &p.rollouts);
  r.read("command_vx_mps", &p.command_vx_mps);
  r.finish();
  for (const auto& [key, v] : {std::pair{"training_seeds", p.training_seeds},
                               {"envs", p.envs}, {"rollouts", p.rollouts}}) {
    if (v <= 0) root.fail_key(key, "expected a positive integer");
  }
  if (p.command_vx_mps == 0.0 || std::abs(p.command_vx_mps) > 1.2) {
    root.fail_key("command_vx_mps",
                  "expected a non-zero speed within the training range [-1.0, 1.2] m/s");
  }
  return p;
}

std::vector<EpisodeSpec> plan_episodes(const Protocol& p) {
  // before session 15 each condition's name went into its seeds, so conditions were not paired
  static const std::uint64_t kPairedConditionHash = stable_hash(EvalCondition{}.name);
  std::vector<EpisodeSpec> plan;
  plan.reserve(p.methods.size() * p.episodes_per_method());
  for (const MethodSpec& m : p.methods) {
    for (const EvalCondition& c : p.conditions) {
      for (std::size_t ti = 0; ti < p.terrains.size(); ++ti) {
        const std::string& t = p.terrains[ti];
        const bool backward = !p.settings.empty() && p.settings[ti].backward;
        for (int level : p.levels) {
          for (int seed = 0; seed < p.training_seeds; ++seed) {
            for (int env = 0; env < p.envs; ++env) {
              for (int rollout = 0; rollout < p.rollouts; ++rollout) {
                EpisodeSpec s;
                s.key = EpisodeKey{m.name, c.name, t, level, seed, env, rollout};
                s.plan_index = plan.size();
                // everything but the method and the condition: paired comparisons across
                // methods and across conditions. An episode under point loss or a failed
                // sensor starts where its nominal twin starts, with the same randomization and
                // the same draws of every stream, so a condition's row differs from the
                // nominal one by the condition alone (common random numbers). The name
                // hashed is the default condition's, which keeps every nominal seed as it was.
                std::uint64_t h = mix64(p.run_seed);
                for (std::uint64_t part :
                     {kPairedConditionHash, stable_hash(t), static_cast<std::uint64_t>(level),
                      static_cast<std::uint64_t>(seed), static_cast<std::uint64_t>(env),
                      static_cast<std::uint64_t>(rollout)}) {
                  h = mix64(h ^ part);
                }
                s.episode_seed = h;
                s.command_vx_mps = backward ? -p.command_vx_mps : p.command_vx_mps;
                plan.push_back(std::move(s));
              }
            }
          }
        }
      }
    }
  }
  return plan;
}

std::vector<EpisodeSpec> shard_of(const std::vector<EpisodeSpec>& plan, int index, int count) {
  if (count <= 0 || index < 0 || index >= count) {
    throw std::invalid_argument("shard " + std::to_string(index) + "/" + std::to_string(count) +
                                ": expected 0 <= i < N");
  }
  std::vector<EpisodeSpec> out;
  for (std::size_t i = static_cast<std::size_t>(index); i < plan.size();
       i += static_cast<std::size_t>(count)) {
    out.push_back(plan[i]);
  }
  return out;
}

EpisodeSpec planned_episode(const Protocol& p, const EpisodeKey& key) {
  const auto refuse = [&p](const std::string& what) {
    throw std::invalid_argument("protocol '" + p.name + "' (" + p.source.string() + "): " + what);
  };
  const auto join = [](const auto& values, const auto& text) {
    std::string s;
    for (const auto& v : values) s += (s.empty() ? "" : ", ") + text(v);
    return s;
  };
  const auto quoted = [](const std::string& s) { return "'" + s + "'"; };
  const auto named = [](const std::string& name) { return [&name](const auto& e) { return e.name == name; }; };
  if (std::none_of(p.methods.begin(), p.methods.end(), named(key.method))) {
    refuse("no method " + quoted(key.method) + "; it has " +
           join(p.methods, [&](const MethodSpec& m) { return quoted(m.name); }));
  }
  if (std::none_of(p.conditions.begin(), p.conditions.end(), named(key.condition))) {
    refuse("no condition " + quoted(key.condition) + "; it has " +
           join(p.conditions, [&](const EvalCondition& c) { return quoted(c.name); }));
  }
  if (std::find(p.terrains.begin(), p.terrains.end(), key.terrain) == p.terrains.end()) {
    refuse(std::string(p.settings.empty() ? "no terrain " : "no setting ") + quoted(key.terrain) +
           "; it has " + join(p.terrains, quoted));
  }
  if (std::find(p.levels.begin(), p.levels.end(), key.level) == p.levels.end()) {
    refuse("no level " + std::to_string(key.level) + "; it has " +
           join(p.levels, [](int l) { return std::to_string(l); }) +
           (p.settings.empty() ? "" : " (exact-value settings are level -1)"));
  }
  const auto in_range = [&](const char* name, int value, int count) {
    if (value < 0 || value >= count) {
      refuse(std::string("no ") + name + " " + std::to_string(value) + "; expected 0.." +
             std::to_string(count - 1));
    }
  };
  in_range("training seed", key.seed, p.training_seeds);
  in_range("environment", key.env, p.envs);
  in_range("rollout", key.rollout, p.rollouts);
  for (EpisodeSpec& s : plan_episodes(p)) {
    if (s.key == key) return s;
  }
  refuse("the plan has no episode with this key");  // unreachable when the checks above pass
  return {};
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t a = 0, b = 0;
      const int i = std::stoi(text.substr(0, slash), &a);
      const int n = std::stoi(text.substr(slash + 1), &b);
      if (a == slash && b == text.size() - slash - 1 && n > 0 && i >= 0 && i < n) return {i, n};
    }
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("--shard '" + text + "': expected i/N with 0 <= i < N, e.g. 0/4");
}

}  // namespace unipoint
