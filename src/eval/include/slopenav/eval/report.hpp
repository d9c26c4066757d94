#pragma once
// The flight report: one self-contained HTML page (web/report.html with the flight's data
// embedded) that opens offline in any browser: a top view of the world with the flown
// trajectory, the distance to the nearest obstacle over time with the drone-size and
// avoidance-distance lines, speed, stick versus flown velocity, battery and LED state, events,
// compute times, and a 3D view of the map and trajectory.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "slopenav/eval/flight_record.hpp"
#include "slopenav/world/world.hpp"

namespace slopenav::eval {

struct ReportInputs {
  const FlightRecord& record;
  const nlohmann::json& summary;
  const world::World& world;
  std::span<const Vec3f> map_points;  ///< e.g. the registered cloud, downsampled
};

/// The data object the page reads (exposed for tests).
nlohmann::json reportData(const ReportInputs& inputs);

/// Writes the page; throws std::runtime_error when the file cannot be written.
void writeReport(const std::filesystem::path& file, const ReportInputs& inputs);

}  // namespace slopenav::eval
