#pragma once
// What a piece of the simulated world is. Reports, collision events and the evaluator name
// objects by kind ("hit a wire_rope"), so each kind has a stable lower-case name.

#include <cstdint>
#include <optional>
#include <string_view>

namespace slopenav::world {

enum class ObjectKind : std::uint8_t {
  Terrain,
  Trunk,
  Branch,
  Foliage,
  Vine,
  Post,
  WireRope,
  Net,
  ScaffoldRod,
  Box,
  Stone,
  Stairs,
  Person,
};

inline constexpr int kObjectKindCount = 13;

/// Stable name of a kind: "terrain", "trunk", "branch", "foliage", "vine", "post", "wire_rope",
/// "net", "scaffold_rod", "box", "stone", "stairs", "person".
std::string_view toString(ObjectKind kind);

/// The kind with that name, if any.
std::optional<ObjectKind> objectKindFromString(std::string_view name);

}  // namespace slopenav::world
