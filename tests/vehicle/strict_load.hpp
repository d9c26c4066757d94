#pragma once
// For tests: parameters parsed from YAML text as a top-level file would be (unknown keys fail).

#include <string>

#include "slopenav/common/config.hpp"

namespace slopenav::vehicle::testing {

template <typename Params>
Params loadStrict(const std::string& text, const std::string& source = "vehicle.yaml") {
  const ConfigNode node = ConfigNode::fromString(text, source);
  Params params = Params::fromYaml(node);
  node.finish();
  return params;
}

}  // namespace slopenav::vehicle::testing
