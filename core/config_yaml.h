#pragma once
// YAML configuration reading with errors a user can act on. Every error is one line naming the
// file, the line, the key path from the document root and what was expected, e.g.
//   robot.yaml:12:7: key 'actuators.kp': expected a number, got 'stiff'
// Maps are read through MapReader, which rejects keys nobody asked for: a misspelt option is an
// error, never silently ignored.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace unipoint {

// The error type of bad configuration (a std::runtime_error, as for every bad input).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A YAML node that knows where it came from: the source file and its key path.
class ConfigNode {
 public:
  // Parses a file; a syntax error names the file, line and column.
  static ConfigNode load_file(const std::filesystem::path& path);
  // Parses text; `source_name` stands in for the file name in messages.
  static ConfigNode parse(std::string_view text, std::string source_name);

  ConfigNode(YAML::Node node, std::string source, std::string key_path);

  const std::string& source() const { return source_; }
  // Dotted key path from the root, with [i] for sequence elements; "" for the root.
  const std::string& key_path() const { return key_path_; }
  const YAML::Node& yaml() const { return node_; }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }

  // Converts this node; throws ConfigError naming what was expected.
  template <typename T>
  T as() const;
  // Elements of a sequence (throws if this is not one).
  std::vector<ConfigNode> elements() const;
  // Map keys in file order (throws if this is not a map).
  std::vector<std::string> keys() const;
  // The child at `key` or nullopt (throws if this is not a map).
  std::optional<ConfigNode> find(std::string_view key) const;

  // Throws ConfigError: "<source>:<line>:<col>: key '<path>': <message>".
  [[noreturn]] void fail(std::string_view message) const;
  // Fails naming `key` of this map, whether or not the file has it (a value checked after
  // reading may be a default, or a default that a sibling key made invalid). Present: as
  // fail() at that key's line. Absent (or this node is not a map): at this node's line, with
  // key path "<path>.<key>" and "(not in the file: the default value)" after the message.
  [[noreturn]] void fail_key(std::string_view key, std::string_view message) const;

 private:
  YAML::Node node_;
  std::string source_;
  std::string key_path_;
};

// Reads the keys of one map and, at finish(), rejects any key that was not read.
class MapReader {
 public:
  // Throws if `node` is not a map (a null node reads as an empty map: "section:" with nothing).
  explicit MapReader(ConfigNode node);

  // Optional key: leaves *value unchanged (its default) when absent.
  template <typename T>
  void read(std::string_view key, T* value);
  // Required key: throws when absent.
  template <typename T>
  T require(std::string_view key);
  // A nested node, marked as read; nullopt when absent.
  std::optional<ConfigNode> child(std::string_view key);
  bool has(std::string_view key) const;
  const ConfigNode& node() const { return node_; }

  // Throws ConfigError on the first key that no read/require/child asked for, listing the
  // accepted ones.
  void finish() const;

 private:
  ConfigNode node_;
  std::vector<std::string> asked_;  // keys asked for, in order
};

// Human-readable name of what T expects, for messages ("a number", "true or false", ...).
template <typename T>
std::string expected_name();

extern template double ConfigNode::as<double>() const;
extern template float ConfigNode::as<float>() const;
extern template int ConfigNode::as<int>() const;
extern template std::int64_t ConfigNode::as<std::int64_t>() const;
extern template std::uint64_t ConfigNode::as<std::uint64_t>() const;
extern template bool ConfigNode::as<bool>() const;
extern template std::string ConfigNode::as<std::string>() const;
extern template std::vector<double> ConfigNode::as<std::vector<double>>() const;
extern template std::vector<std::string> ConfigNode::as<std::vector<std::string>>() const;

template <typename T>
void MapReader::read(std::string_view key, T* value) {
  if (auto c = child(key)) *value = c->template as<T>();
}

template <typename T>
T MapReader::require(std::string_view key) {
  auto c = child(key);
  if (!c) {
    const std::string path =
        node_.key_path().empty() ? std::string(key) : node_.key_path() + "." + std::string(key);
    ConfigNode(node_.yaml(), node_.source(), path)
        .fail("required key is missing (expected " + expected_name<T>() + ")");
  }
  return c->template as<T>();
}

}  // namespace unipoint
