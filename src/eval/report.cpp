#include "slopenav/eval/report.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "slopenav/common/rng.hpp"
#include "slopenav/world/object_kind.hpp"

namespace slopenav::eval {

extern const char* const kReportTemplate;

namespace {

constexpr std::size_t kWorldPoints = 30000;
constexpr std::size_t kMapPoints = 40000;
constexpr double kMarginM = 6.0;  // world shown around the flown area

struct Columns {
  nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array(), z = nlohmann::json::array();
  void add(const Vec3& p) {
    // Centimetres are enough for a picture and keep the page small.
    x.push_back(std::round(p.x() * 100.0) / 100.0);
    y.push_back(std::round(p.y() * 100.0) / 100.0);
    z.push_back(std::round(p.z() * 100.0) / 100.0);
  }
};

// Points sampled uniformly (by area and by length) on the world's surfaces near the flight.
nlohmann::json worldPoints(const world::World& world, const world::Aabb& area) {
  Rng rng(0x7E9u);
  std::vector<std::string> kind_names;
  auto kindIndex = [&kind_names](world::ObjectKind kind) {
    const std::string name(world::toString(kind));
    const auto it = std::find(kind_names.begin(), kind_names.end(), name);
    if (it != kind_names.end()) return static_cast<int>(it - kind_names.begin());
    kind_names.push_back(name);
    return static_cast<int>(kind_names.size() - 1);
  };
  // Surface measure in the area: triangles by area, curves by length times a visible width.
  double total = 0.0;
  auto inArea = [&area](const Vec3& p) { return area.contains(p); };
  for (const auto& mesh : world.meshes) {
    for (const auto& t : mesh.triangles) {
      const Vec3 a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                 c = mesh.vertices[t[2]].cast<double>();
      if (inArea(a)) total += 0.5 * (b - a).cross(c - a).norm();
    }
  }
  for (const auto& curve : world.curves) {
    for (std::size_t i = 1; i < curve.points.size(); ++i) {
      const Vec3 a = curve.points[i - 1].position.cast<double>();
      if (inArea(a)) total += 0.3 * (curve.points[i].position.cast<double>() - a).norm();
    }
  }
  const double per_unit = total > 0 ? static_cast<double>(kWorldPoints) / total : 0.0;
  Columns cols;
  nlohmann::json kinds = nlohmann::json::array();
  auto emit = [&](double measure, world::ObjectKind kind, const auto& sample) {
    // Expected count measure * per_unit, drawn so that small pieces still appear sometimes.
    const double expected = measure * per_unit;
    std::size_t n = static_cast<std::size_t>(expected);
    if (rng.uniform() < expected - static_cast<double>(n)) ++n;
    for (std::size_t k = 0; k < n; ++k) {
      cols.add(sample());
      kinds.push_back(kindIndex(kind));
    }
  };
  for (const auto& mesh : world.meshes) {
    for (const auto& t : mesh.triangles) {
      const Vec3 a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                 c = mesh.vertices[t[2]].cast<double>();
      if (!inArea(a)) continue;
      emit(0.5 * (b - a).cross(c - a).norm(), mesh.kind, [&] {
        double u = rng.uniform(), v = rng.uniform();
        if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
        return (a + u * (b - a) + v * (c - a)).eval();
      });
    }
  }
  for (const auto& curve : world.curves) {
    for (std::size_t i = 1; i < curve.points.size(); ++i) {
      const Vec3 a = curve.points[i - 1].position.cast<double>(), b = curve.points[i].position.cast<double>();
      if (!inArea(a)) continue;
      emit(0.3 * (b - a).norm(), curve.kind, [&] { return (a + rng.uniform() * (b - a)).eval(); });
    }
  }
  return {{"x", cols.x}, {"y", cols.y}, {"z", cols.z}, {"kind", kinds}, {"kind_names", kind_names}};
}

const char* ledName(const vehicle::LedState& led) {
  if (led.flashing) return "flashing_red";
  switch (led.color) {
    case vehicle::LedColor::Green:
      return "green";
    case vehicle::LedColor::Red:
      return "red";
    case vehicle::LedColor::Off:
      return "off";
  }
  return "off";
}

nlohmann::json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json reportData(const ReportInputs& in) {
  const FlightRecord& r = in.record;
  world::Aabb flown;
  for (const auto& s : r.series) flown.add(s.position);
  if (flown.empty()) flown = in.world.bounds;
  flown.inflate(kMarginM);
  flown.min.z() = -1e9;  // everything below and above the flight shows in the top view
  flown.max.z() = 1e9;

  nlohmann::json t = nlohmann::json::array(), d_min = nlohmann::json::array(),
                 clearance = nlohmann::json::array(), speed = nlohmann::json::array(),
                 stick = nlohmann::json::array(), flown_forward = nlohmann::json::array(),
                 battery = nlohmann::json::array(), led = nlohmann::json::array();
  Columns trajectory;
  for (const auto& s : r.series) {
    t.push_back(s.t);
    d_min.push_back(finiteOrNull(s.d_min));
    clearance.push_back(finiteOrNull(s.clearance));
    speed.push_back(s.velocity.norm());
    // Forward is the stick's direction when it asks for motion, else the flown direction.
    const double asked = s.stick_velocity.norm();
    stick.push_back(asked);
    flown_forward.push_back(asked > 1e-3 ? s.velocity.dot(s.stick_velocity / asked) : s.velocity.norm());
    battery.push_back(s.battery_percent);
    led.push_back(ledName(s.led));
    trajectory.add(s.position);
  }
  Columns map;
  const std::size_t stride = std::max<std::size_t>(1, in.map_points.size() / kMapPoints + 1);
  for (std::size_t i = 0; i < in.map_points.size(); i += stride) map.add(in.map_points[i].cast<double>());

  nlohmann::json collisions = nlohmann::json::array();
  for (const auto& c : r.contacts) {
    collisions.push_back({{"time_s", toSeconds(c.time)},
                          {"kind", world::toString(c.kind)},
                          {"position", {c.drone_position.x(), c.drone_position.y(), c.drone_position.z()}}});
  }
  return {{"summary", in.summary},
          {"series",
           {{"t", t},
            {"d_min", d_min},
            {"clearance", clearance},
            {"speed", speed},
            {"stick_forward_mps", stick},
            {"flown_forward_mps", flown_forward},
            {"battery_percent", battery},
            {"led", led}}},
          {"trajectory", {{"x", trajectory.x}, {"y", trajectory.y}, {"z", trajectory.z}}},
          {"world_points", worldPoints(in.world, flown)},
          {"map_points", {{"x", map.x}, {"y", map.y}, {"z", map.z}}},
          {"collisions", collisions}};
}

void writeReport(const std::filesystem::path& file, const ReportInputs& inputs) {
  std::string page = kReportTemplate;
  const std::string marker = "/*SLOPENAV_DATA*/";
  const auto at = page.find(marker);
  if (at == std::string::npos) throw std::runtime_error("the report template has no data marker");
  // "</" could end the script element early; JSON allows the escaped form.
  std::string data = reportData(inputs).dump();
  for (std::size_t pos = 0; (pos = data.find("</", pos)) != std::string::npos; pos += 3)
    data.replace(pos, 2, "<\\/");
  page.replace(at, marker.size(), data);
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", file.string()));
  out << page;
}

}  // namespace slopenav::eval
