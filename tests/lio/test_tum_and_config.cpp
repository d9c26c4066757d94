// TUM trajectory export and the configuration file.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "slopenav/lio/lio_config.hpp"
#include "slopenav/lio/so3.hpp"
#include "slopenav/lio/tum_trajectory.hpp"

using namespace slopenav;
using namespace slopenav::lio;

TEST(Tum, OneLinePerPoseWithExactStampsAndUnitQuaternions) {
  std::vector<StampedPose> trajectory;
  trajectory.push_back({1'700'000'000'123'456'789, {Vec3(1.5, -2.25, 3.0), expSO3(Vec3(0.1, 0.2, 0.3))}});
  trajectory.push_back({5, {Vec3(0, 0, 0), Quat(2.0, 0.0, 0.0, 0.0)}});  // not normalised on input
  std::ostringstream out;
  writeTum(out, trajectory);

  std::istringstream in(out.str());
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].substr(0, lines[0].find(' ')), "1700000000.123456789");
  EXPECT_EQ(lines[1].substr(0, lines[1].find(' ')), "0.000000005");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::istringstream fields(lines[i]);
    double t, x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw);
    std::string extra;
    EXPECT_FALSE(fields >> extra) << "more than 8 fields";
    EXPECT_NEAR(x, trajectory[i].pose.position.x(), 1e-9);
    EXPECT_NEAR(y, trajectory[i].pose.position.y(), 1e-9);
    EXPECT_NEAR(z, trajectory[i].pose.position.z(), 1e-9);
    const Quat q(qw, qx, qy, qz);
    EXPECT_NEAR(q.norm(), 1.0, 1e-8);
    EXPECT_NEAR(q.angularDistance(trajectory[i].pose.orientation.normalized()), 0.0, 1e-8);
  }
}

TEST(Tum, SavingToAnUnwritablePathNamesTheFile) {
  try {
    saveTum("/nonexistent-folder/trajectory.txt", {});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/trajectory.txt"), std::string::npos);
  }
}

TEST(LioConfig, ShippedFileLoadsWithTheDefaults) {
  const auto root = ConfigNode::loadFile(std::filesystem::path(SLOPENAV_CONFIG_DIR) / "lio.yaml");
  const LioConfig c = LioConfig::fromYaml(root);
  root.finish();
  const LioConfig defaults;
  EXPECT_DOUBLE_EQ(c.scan.voxel, defaults.scan.voxel);
  EXPECT_DOUBLE_EQ(c.map.insert_voxel, defaults.map.insert_voxel);
  EXPECT_DOUBLE_EQ(c.map.cube_side, defaults.map.cube_side);
  EXPECT_DOUBLE_EQ(c.registration.max_neighbour_distance, defaults.registration.max_neighbour_distance);
  EXPECT_DOUBLE_EQ(c.registration.measurement_variance, defaults.registration.measurement_variance);
  EXPECT_EQ(c.registration.max_iterations, defaults.registration.max_iterations);
  EXPECT_DOUBLE_EQ(c.imu_noise.gyro_variance, defaults.imu_noise.gyro_variance);
  EXPECT_DOUBLE_EQ(c.imu_noise.accel_bias_walk_variance, defaults.imu_noise.accel_bias_walk_variance);
  EXPECT_TRUE(c.extrinsics.imu_in_lidar.position.isApprox(defaults.extrinsics.imu_in_lidar.position));
  EXPECT_TRUE(c.extrinsics.lidar_in_body.position.isApprox(defaults.extrinsics.lidar_in_body.position));
  EXPECT_EQ(c.initialisation.samples, defaults.initialisation.samples);
}

TEST(LioConfig, ErrorsNameTheKeyAndWhatIsAllowed) {
  const auto expectError = [](const std::string& text, const std::string& part) {
    try {
      const auto root = ConfigNode::fromString(text, "lio.yaml");
      LioConfig::fromYaml(root);
      root.finish();
      FAIL() << "expected a ConfigError for: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError("scan: {voxel: -0.5}\n", "scan.voxel");
  expectError("registration: {max_iterations: 0}\n", "registration.max_iterations");
  expectError("registration: {max_iteration: 3}\n", "unknown key");
  expectError("extrinsics: {lidar_in_body_rpy_deg: [0, 0]}\n", "extrinsics.lidar_in_body_rpy_deg");
  expectError("initialisation: {samples: 3}\n", "initialisation.samples");
  expectError("map: {cube_side: 50}\n", "map.cube_side");
}

TEST(LioConfig, ExtrinsicAnglesAreReadInDegrees) {
  const auto root = ConfigNode::fromString("extrinsics: {lidar_in_body_rpy_deg: [0, 0, 90]}\n", "lio.yaml");
  const LioConfig c = LioConfig::fromYaml(root);
  root.finish();
  EXPECT_TRUE((c.extrinsics.lidar_in_body.orientation * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
}
