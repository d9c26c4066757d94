#pragma once
// Can the drone be where the scenario puts it? Checked against the world built for the scenario
// (the Simulator's constructor does, before the first step), so that a start inside a box, under
// the ground or against a net, or a waypoint inside an obstacle, stops with a message instead of
// a flight that begins in a collision.

#include "slopenav/sim/scenario.hpp"
#include "slopenav/world/scene.hpp"
#include "slopenav/world/world.hpp"

namespace slopenav::sim {

/// Throws ConfigError naming the scenario file, the key of the point (`start.position` or
/// `pilot.waypoints[i].p`), its position, and what is wrong (and with which object kind), unless
/// - every point (the start and each waypoint) lies over the terrain, at least `drone_size_m`
///   above the ground, inside no box, stone or stairs, and farther than `drone_size_m` from every
///   object: the start against the actors too (where they are at t = 0), the waypoints against
///   the static world (the actors move; crossing the route is what some are for);
/// - the take-off column is free: the drone rests on the first surface straight below the start
///   (it must be terrain, a box, a stone or stairs) and climbs vertically to the start, so every
///   point of that segment is farther than `drone_size_m` from everything but what it rests on.
/// A sphere of the drone's size encloses its body at any yaw.
void checkScenarioGeometry(const Scenario& scenario, const world::World& world, const world::Scene& scene,
                           double drone_size_m);

/// The same on the scenario's world built here (to check scenarios before any flight starts).
void checkScenarioGeometry(const Scenario& scenario, double drone_size_m);

}  // namespace slopenav::sim
