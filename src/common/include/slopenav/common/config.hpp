#pragma once
// Typed, validated configuration from YAML.
//
// Every module keeps its parameters in a plain struct whose member initialisers are the
// defaults (the paper's, or its field configuration's), and reads overrides through a
// ConfigNode. Any problem stops with a ConfigError whose message names the file, the key and
// what is allowed:
//   config/map.yaml: key 'probability.p_hit': expected a number in (0.5, 1], got 1.5
// Keys that are never read are rejected by finish(), so a typo cannot pass silently.

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "slopenav/common/pose.hpp"
#include "slopenav/common/types.hpp"

namespace YAML {
class Node;
}

namespace slopenav {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The allowed interval of a numeric value; each end may be open or closed.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
  static Range any() { return {}; }

  /// Finite and within the bounds (an unbounded end still excludes the infinities).
  bool contains(double v) const;
  /// The interval for a message, bounds in %g style: "(0.5, 1]", "[0, inf)", "[1e-06, 1e+308]".
  std::string describe() const;
};

/// One YAML mapping of a configuration file.
class ConfigNode {
 public:
  /// Parses a file. A missing or malformed file, or a top level that is not a mapping, is a
  /// ConfigError naming the file.
  static ConfigNode loadFile(const std::filesystem::path& file);
  /// Parses text, reported under `source_name` in messages (tests, embedded defaults).
  static ConfigNode fromString(const std::string& text, const std::string& source_name);

  ConfigNode(const ConfigNode&) = default;
  ConfigNode& operator=(const ConfigNode&) = default;
  ~ConfigNode();

  /// The file (or source name) this node comes from.
  const std::string& source() const;
  /// Dotted path of a key of this node, as printed in messages.
  std::string keyPath(std::string_view key) const;

  bool has(std::string_view key) const;
  /// Throws unless the key is present.
  void require(std::string_view key) const;

  /// A nested mapping; throws when absent or not a mapping.
  ConfigNode child(std::string_view key) const;
  std::optional<ConfigNode> optionalChild(std::string_view key) const;
  /// A sequence of mappings (e.g. the segments of a pilot script); empty when absent.
  std::vector<ConfigNode> childList(std::string_view key) const;

  // Optional values: when the key is absent the value keeps its default. Present values are
  // type- and range-checked.
  void read(std::string_view key, double& value, const Range& range) const;
  void read(std::string_view key, int& value, int min, int max) const;
  void read(std::string_view key, bool& value) const;
  /// A string; when `allowed` is not empty the value must be one of them.
  void read(std::string_view key, std::string& value, const std::vector<std::string>& allowed = {}) const;
  /// A sequence of three numbers, each in `range`.
  void read(std::string_view key, Vec3& value, const Range& range) const;
  /// A sequence of numbers, each in `range`; `exact_size` 0 means any length.
  void read(std::string_view key, std::vector<double>& values, const Range& range,
            std::size_t exact_size = 0) const;
  /// A list of [x, y, z] points, each coordinate in `range`.
  void read(std::string_view key, std::vector<Vec3>& points, const Range& range) const;
  /// A rigid pose written as the keys `position_m: [x, y, z]` (each in `position_range`) and
  /// `rpy_deg: [roll, pitch, yaw]` (R = Rz Ry Rx) of this node; absent keys keep `pose`'s value.
  void readPose(Pose& pose, const Range& position_range) const;
  /// An angle written in degrees in the file, stored in radians.
  void readDegrees(std::string_view key, double& radians, const Range& degrees_range) const;

  /// Throws on the first key of this node or of any child taken from it that was never read.
  void finish() const;

  /// Formats an error about `key` of this node: "<file>: key '<path>': <what>".
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

 private:
  struct State;
  explicit ConfigNode(std::shared_ptr<State> state);
  YAML::Node valueOf(std::string_view key) const;  // marks the key as read
  std::shared_ptr<State> state_;
};

/// Loads a whole file into a parameter struct with `static T fromYaml(const ConfigNode&)`, then
/// rejects every key it did not read.
template <typename T>
T loadConfigFile(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::loadFile(file);
  T value = T::fromYaml(root);
  root.finish();
  return value;
}

}  // namespace slopenav
