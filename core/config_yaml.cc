#include "core/config_yaml.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"

namespace unipoint {
namespace {

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

std::string location(const std::string& source, const YAML::Mark& mark) {
  std::ostringstream s;
  s << source;
  // yaml-cpp marks are 0-based; -1 means unknown (e.g. a node made in code)
  if (mark.line >= 0) s << ":" << mark.line + 1 << ":" << mark.column + 1;
  return s.str();
}

// Scalar conversion through yaml-cpp with our own range and finiteness checks.
template <typename T>
T convert_scalar(const ConfigNode& n) {
  if (!n.yaml().IsScalar()) {
    n.fail("expected " + expected_name<T>() + ", got " + describe_node(n.yaml()));
  }
  T value{};
  if (!YAML::convert<T>::decode(n.yaml(), value)) {
    n.fail("expected " + expected_name<T>() + ", got " + describe_node(n.yaml()));
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) {
      n.fail("expected a finite number, got " + describe_node(n.yaml()));
    }
  }
  return value;
}

}  // namespace

template <> std::string expected_name<double>() { return "a number"; }
template <> std::string expected_name<float>() { return "a number"; }
template <> std::string expected_name<int>() { return "an integer"; }
template <> std::string expected_name<std::int64_t>() { return "an integer"; }
template <> std::string expected_name<std::uint64_t>() { return "a non-negative integer"; }
template <> std::string expected_name<bool>() { return "true or false"; }
template <> std::string expected_name<std::string>() { return "a string"; }
template <> std::string expected_name<std::vector<double>>() { return "a sequence of numbers"; }
template <> std::string expected_name<std::vector<std::string>>() {
  return "a sequence of strings";
}

ConfigNode::ConfigNode(YAML::Node node, std::string source, std::string key_path)
    : node_(std::move(node)), source_(std::move(source)), key_path_(std::move(key_path)) {}

ConfigNode ConfigNode::load_file(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  return parse(text, path.string());
}

ConfigNode ConfigNode::parse(std::string_view text, std::string source_name) {
  try {
    return ConfigNode(YAML::Load(std::string(text)), source_name, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(location(source_name, e.mark) + ": malformed YAML: " + e.msg);
  }
}

void ConfigNode::fail(std::string_view message) const {
  std::string where = location(source_, node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark());
  if (key_path_.empty()) throw ConfigError(where + ": document: " + std::string(message));
  throw ConfigError(where + ": key '" + key_path_ + "': " + std::string(message));
}

void ConfigNode::fail_key(std::string_view key, std::string_view message) const {
  if (node_.IsMap()) {
    if (auto child = find(key)) child->fail(message);
  }
  const std::string path =
      key_path_.empty() ? std::string(key) : key_path_ + "." + std::string(key);
  ConfigNode(node_, source_, path)
      .fail(std::string(message) + " (not in the file: the default value)");
}

template <typename T>
T ConfigNode::as() const {
  if constexpr (std::is_same_v<T, std::vector<double>> ||
                std::is_same_v<T, std::vector<std::string>>) {
    if (!node_.IsSequence()) {
      fail("expected " + expected_name<T>() + ", got " + describe_node(node_));
    }
    T out;
    for (const ConfigNode& e : elements()) out.push_back(e.as<typename T::value_type>());
    return out;
  } else {
    return convert_scalar<T>(*this);
  }
}

template double ConfigNode::as<double>() const;
template float ConfigNode::as<float>() const;
template int ConfigNode::as<int>() const;
template std::int64_t ConfigNode::as<std::int64_t>() const;
template std::uint64_t ConfigNode::as<std::uint64_t>() const;
template bool ConfigNode::as<bool>() const;
template std::string ConfigNode::as<std::string>() const;
template std::vector<double> ConfigNode::as<std::vector<double>>() const;
template std::vector<std::string> ConfigNode::as<std::vector<std::string>>() const;

std::vector<ConfigNode> ConfigNode::elements() const {
  if (!node_.IsSequence()) fail("expected a sequence, got " + describe_node(node_));
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], source_, key_path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_.IsMap()) fail("expected a map, got " + describe_node(node_));
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

std::optional<ConfigNode> ConfigNode::find(std::string_view key) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe_node(node_));
  for (const auto& kv : node_) {
    if (kv.first.Scalar() == key) {
      const std::string path =
          key_path_.empty() ? std::string(key) : key_path_ + "." + std::string(key);
      return ConfigNode(kv.second, source_, path);
    }
  }
  return std::nullopt;
}

MapReader::MapReader(ConfigNode node) : node_(std::move(node)) {
  if (node_.is_null()) {
    node_ = ConfigNode(YAML::Node(YAML::NodeType::Map), node_.source(), node_.key_path());
  } else if (!node_.is_map()) {
    node_.fail("expected a map of keys, got " + describe_node(node_.yaml()));
  }
  // duplicate keys are almost always a paste error; yaml-cpp keeps both, so catch them here
  std::vector<std::string> seen;
  for (const auto& kv : node_.yaml()) {
    const std::string k = kv.first.Scalar();
    if (std::find(seen.begin(), seen.end(), k) != seen.end()) {
      ConfigNode(kv.first, node_.source(), node_.key_path()).fail("duplicate key '" + k + "'");
    }
    seen.push_back(k);
  }
}

bool MapReader::has(std::string_view key) const { return node_.find(key).has_value(); }

std::optional<ConfigNode> MapReader::child(std::string_view key) {
  // every key asked for counts as accepted, present or not, so finish() can list them all
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.emplace_back(key);
  return node_.find(key);
}

void MapReader::finish() const {
  for (const auto& kv : node_.yaml()) {
    const std::string k = kv.first.Scalar();
    if (std::find(asked_.begin(), asked_.end(), k) != asked_.end()) continue;
    std::string accepted;
    for (const std::string& c : asked_) accepted += (accepted.empty() ? "" : ", ") + c;
    const std::string path = node_.key_path().empty() ? k : node_.key_path() + "." + k;
    ConfigNode(kv.first, node_.source(), path)
        .fail("unknown key (expected one of: " + (accepted.empty() ? "none" : accepted) + ")");
  }
}

}  // namespace unipoint
