#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "slopenav/sim/recording.hpp"

using namespace slopenav;

TEST(LidarLog, RoundTripIsExactAndTruncationIsReported) {
  const auto file = std::filesystem::temp_directory_path() / "slopenav_test_lidar.bin";
  std::vector<msgs::LidarFrame> frames(3);
  for (int f = 0; f < 3; ++f) {
    frames[f].timebase_ns = 33'333'333LL * f;
    frames[f].lidar_id = 2;
    for (int i = 0; i < 100 * (f + 1); ++i) {
      msgs::LidarPoint p;
      p.x = i % 7 == 0 ? 0.0f : 0.1f * i;
      p.y = -0.05f * i;
      p.z = i % 7 == 0 ? 0.0f : 1.5f;
      p.offset_time_ns = static_cast<std::uint32_t>(5000 * i);
      p.reflectivity = static_cast<std::uint8_t>(i % 101);
      p.line = static_cast<std::uint8_t>(i % 4);
      frames[f].points.push_back(p);
    }
  }
  {
    sim::LidarLogWriter writer(file);
    for (const auto& f : frames) writer.write(f);
  }
  sim::LidarLogReader reader(file);
  for (const auto& expected : frames) {
    const auto got = reader.next();
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(got->timebase_ns, expected.timebase_ns);
    EXPECT_EQ(got->lidar_id, expected.lidar_id);
    ASSERT_EQ(got->points.size(), expected.points.size());
    EXPECT_EQ(0, std::memcmp(got->points.data(), expected.points.data(),
                             expected.points.size() * sizeof(msgs::LidarPoint)));
  }
  EXPECT_FALSE(reader.next().has_value());
  EXPECT_EQ(std::filesystem::file_size(file), 8 + 3 * 16 + 600 * 20u);

  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 10);
  sim::LidarLogReader truncated(file);
  truncated.next();
  truncated.next();
  EXPECT_THROW(truncated.next(), std::runtime_error);
  std::ofstream(file) << "not a log";
  EXPECT_THROW(sim::LidarLogReader{file}, std::runtime_error);
}
