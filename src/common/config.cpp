#include "slopenav/common/config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace slopenav {

bool Range::contains(double v) const {
  // A value read from a file or a command line is a number: never NaN nor an infinity, even
  // where the range itself is unbounded.
  if (!std::isfinite(v)) return false;
  const bool above_min = min_open ? v > min : v >= min;
  const bool below_max = max_open ? v < max : v <= max;
  return above_min && below_max;
}

std::string Range::describe() const {
  auto bound = [](double b) {
    if (std::isinf(b)) return std::string(b < 0 ? "-inf" : "inf");
    return fmt::format("{:g}", b);
  };
  return fmt::format("{}{}, {}{}", min_open || std::isinf(min) ? "(" : "[", bound(min), bound(max),
                     max_open || std::isinf(max) ? ")" : "]");
}

struct ConfigNode::State {
  YAML::Node node;
  std::string source;
  std::string prefix;  // dotted path of this mapping, "" at the top level
  std::set<std::string, std::less<>> read_keys;
  // Children by key (list items as "key[i]"): asking twice for the same child yields the same
  // state, so keys read by two owners of one section (e.g. the route and the pilot script both
  // reading `pilot.waypoints`) all count as read.
  std::map<std::string, std::shared_ptr<State>, std::less<>> children;

  std::shared_ptr<State> childState(const std::string& key, const YAML::Node& n, const std::string& path) {
    auto& slot = children[key];
    if (!slot) {
      slot = std::make_shared<State>();
      slot->node = n;
      slot->source = source;
      slot->prefix = path;
    }
    return slot;
  }
};

ConfigNode::ConfigNode(std::shared_ptr<State> state) : state_(std::move(state)) {}
ConfigNode::~ConfigNode() = default;

namespace {

std::string describeValue(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

ConfigNode ConfigNode::loadFile(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw ConfigError(fmt::format("{}: configuration file not found", file.string()));
  }
  if (!std::filesystem::is_regular_file(file)) {
    throw ConfigError(
        fmt::format("{}: not a configuration file ({})", file.string(),
                    std::filesystem::is_directory(file) ? "it is a folder" : "not a regular file"));
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not valid YAML: {}", file.string(), e.what()));
  }
  auto state = std::make_shared<State>();
  state->source = file.string();
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(fmt::format("{}: the top level must be a mapping", state->source));
  state->node = root;
  return ConfigNode(state);
}

ConfigNode ConfigNode::fromString(const std::string& text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not valid YAML: {}", source_name, e.what()));
  }
  auto state = std::make_shared<State>();
  state->source = source_name;
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(fmt::format("{}: the top level must be a mapping", source_name));
  state->node = root;
  return ConfigNode(state);
}

const std::string& ConfigNode::source() const { return state_->source; }

std::string ConfigNode::keyPath(std::string_view key) const {
  return state_->prefix.empty() ? std::string(key) : state_->prefix + "." + std::string(key);
}

void ConfigNode::fail(std::string_view key, const std::string& what) const {
  throw ConfigError(fmt::format("{}: key '{}': {}", state_->source, keyPath(key), what));
}

bool ConfigNode::has(std::string_view key) const { return static_cast<bool>(state_->node[std::string(key)]); }

void ConfigNode::require(std::string_view key) const {
  if (!has(key)) fail(key, "missing (this key is required)");
}

YAML::Node ConfigNode::valueOf(std::string_view key) const {
  state_->read_keys.emplace(key);
  return state_->node[std::string(key)];
}

ConfigNode ConfigNode::child(std::string_view key) const {
  require(key);
  auto c = optionalChild(key);
  return *c;
}

std::optional<ConfigNode> ConfigNode::optionalChild(std::string_view key) const {
  if (!has(key)) {
    state_->read_keys.emplace(key);
    return std::nullopt;
  }
  const YAML::Node n = valueOf(key);
  if (!n.IsMap()) fail(key, "expected a mapping, got " + describeValue(n));
  return ConfigNode(state_->childState(std::string(key), n, keyPath(key)));
}

std::vector<ConfigNode> ConfigNode::childList(std::string_view key) const {
  std::vector<ConfigNode> out;
  if (!has(key)) {
    state_->read_keys.emplace(key);
    return out;
  }
  const YAML::Node n = valueOf(key);
  if (!n.IsSequence()) fail(key, "expected a list of mappings, got " + describeValue(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_key = fmt::format("{}[{}]", key, i);
    if (!n[i].IsMap()) fail(item_key, "expected a mapping, got " + describeValue(n[i]));
    out.push_back(ConfigNode(state_->childState(item_key, n[i], keyPath(item_key))));
  }
  return out;
}

namespace {

double asNumber(const ConfigNode& self, std::string_view key, const YAML::Node& n) {
  if (!n.IsScalar()) self.fail(key, "expected a number, got " + describeValue(n));
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v)) self.fail(key, "expected a number, got " + describeValue(n));
  return v;
}

void checkRange(const ConfigNode& self, std::string_view key, double v, const Range& range,
                const std::string& original) {
  if (!range.contains(v)) {
    self.fail(key, fmt::format("expected a number in {}, got {}", range.describe(), original));
  }
}

}  // namespace

void ConfigNode::read(std::string_view key, double& value, const Range& range) const {
  if (!has(key)) {
    state_->read_keys.emplace(key);
    return;
  }
  const YAML::Node n = valueOf(key);
  const double v = asNumber(*this, key, n);
  checkRange(*this, key, v, range, n.Scalar());
  value = v;
}

void ConfigNode::readDegrees(std::string_view key, double& radians, const Range& degrees_range) const {
  double degrees = radToDeg(radians);
  read(key, degrees, degrees_range);
  radians = degToRad(degrees);
}

void ConfigNode::read(std::string_view key, int& value, int min, int max) const {
  if (!has(key)) {
    state_->read_keys.emplace(key);
    return;
  }
  const YAML::Node n = valueOf(key);
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) {
    fail(key, "expected an integer, got " + describeValue(n));
  }
  if (v < min || v > max) fail(key, fmt::format("expected an integer in [{}, {}], got {}", min, max, v));
  value = static_cast<int>(v);
}

void ConfigNode::read(std::string_view key, bool& value) const {
  if (!has(key)) {
    state_->read_keys.emplace(key);
    return;
  }
  const YAML::Node n = valueOf(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    fail(key, "expected true or false, got " + describeValue(n));
  }
  value = v;
}

void ConfigNode::read(std::string_view key, std::string& value,
                      const std::vector<std::string>& allowed) const {
  if (!has(key)) {
    state_->read_keys.emplace(key);
    return;
  }
  const YAML::Node n = valueOf(key);
  if (!n.IsScalar()) fail(key, "expected a string, got " + describeValue(n));
  const std::string v = n.Scalar();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    fail(key, fmt::format("expected one of {}, got '{}'", fmt::join(allowed, ", "), v));
  }
  value = v;
}

void ConfigNode::read(std::string_view key, std::vector<double>& values, const Range& range,
                      std::size_t exact_size) const {
  if (!has(key)) {
    state_->read_keys.emplace(key);
    return;
  }
  const YAML::Node n = valueOf(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers, got " + describeValue(n));
  if (exact_size != 0 && n.size() != exact_size) {
    fail(key, fmt::format("expected a list of {} numbers, got {}", exact_size, n.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double v = asNumber(*this, key, n[i]);
    checkRange(*this, key, v, range, n[i].Scalar());
    out.push_back(v);
  }
  values = std::move(out);
}

void ConfigNode::read(std::string_view key, Vec3& value, const Range& range) const {
  std::vector<double> v{value.x(), value.y(), value.z()};
  read(key, v, range, 3);
  value = Vec3(v[0], v[1], v[2]);
}

void ConfigNode::read(std::string_view key, std::vector<Vec3>& points, const Range& range) const {
  if (!has(key)) {
    state_->read_keys.emplace(key);
    return;
  }
  const YAML::Node n = valueOf(key);
  if (!n.IsSequence()) fail(key, "expected a list of [x, y, z] points, got " + describeValue(n));
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_key = fmt::format("{}[{}]", key, i);
    if (!n[i].IsSequence() || n[i].size() != 3)
      fail(item_key, "expected a list of 3 numbers, got " + describeValue(n[i]));
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis) {
      p[axis] = asNumber(*this, item_key, n[i][axis]);
      checkRange(*this, item_key, p[axis], range, n[i][axis].Scalar());
    }
    out.push_back(p);
  }
  points = std::move(out);
}

void ConfigNode::readPose(Pose& pose, const Range& position_range) const {
  read("position_m", pose.position, position_range);
  Vec3 rpy_deg = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  read("rpy_deg", rpy_deg, Range::closed(-180.0, 180.0));
  if (rpy_deg.allFinite()) pose.orientation = rotationFromRollPitchYaw(rpy_deg * (kPi / 180.0));
}

void ConfigNode::finish() const {
  for (const auto& kv : state_->node) {
    const std::string key = kv.first.as<std::string>();
    if (!state_->read_keys.contains(key)) {
      fail(key, fmt::format("unknown key (allowed here: {})", fmt::join(state_->read_keys, ", ")));
    }
  }
  for (const auto& [key, child] : state_->children) ConfigNode(child).finish();
}

}  // namespace slopenav
