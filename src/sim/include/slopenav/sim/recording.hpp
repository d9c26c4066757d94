#pragma once
// Recorded sensor logs of a flight, in formats a later bag export (or any script) can read.
//
// lidar.bin — the Mid-360 frames exactly as the driver delivers them (little-endian):
//   header:  8 bytes  "SNLIDAR1"
//   frame:   int64 timebase_ns, uint32 lidar_id, uint32 point_count, then point_count records of
//            20 bytes: float32 x, y, z (m, sensor frame), uint32 offset_time_ns,
//            uint8 reflectivity, uint8 tag, uint8 line, uint8 reserved (0)
//   An invalid return is a record with x = y = z = 0.
// imu.csv — one sample per line, the units in the column names:
//   stamp_ns,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2 (ax_g, ay_g, az_g with imu.yaml's
//   output_in_g).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>

#include "slopenav/msgs/imu.hpp"
#include "slopenav/msgs/lidar.hpp"

namespace slopenav::sim {

class LidarLogWriter {
 public:
  explicit LidarLogWriter(const std::filesystem::path& file);
  void write(const msgs::LidarFrame& frame);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

class LidarLogReader {
 public:
  /// Throws std::runtime_error when the file is missing or is not a slopenav LiDAR log.
  explicit LidarLogReader(const std::filesystem::path& file);
  /// The next frame; nullopt at the end. A truncated frame throws std::runtime_error.
  std::optional<msgs::LidarFrame> next();

 private:
  std::filesystem::path file_;
  std::ifstream in_;
};

class ImuLogWriter {
 public:
  /// acceleration_in_g: the samples' specific force is in g (imu.yaml's output_in_g), not m/s^2.
  ImuLogWriter(const std::filesystem::path& file, bool acceleration_in_g);
  void write(const msgs::ImuSample& sample);

 private:
  std::ofstream out_;
};

}  // namespace slopenav::sim
