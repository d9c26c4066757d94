#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "slopenav/common/tum.hpp"

using namespace slopenav;

TEST(Tum, RoundTripKeepsStampsAndPoses) {
  const auto file = std::filesystem::temp_directory_path() / "slopenav_test_tum.txt";
  const std::vector<StampedPose> poses{
      {1'234'567'891, {Vec3(1, -2, 3.5), yawRotation(0.3)}},
      {2'000'000'000, {Vec3(0.000001, 0, 0), Quat(Eigen::AngleAxisd(1.0, Vec3(1, 1, 0).normalized()))}}};
  writeTum(file, poses);
  const auto back = readTum(file);
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(back[i].stamp, poses[i].stamp);
    EXPECT_LT((back[i].pose.position - poses[i].pose.position).norm(), 1e-6);
    EXPECT_LT(back[i].pose.orientation.angularDistance(poses[i].pose.orientation), 1e-8);
  }
  std::ifstream in(file);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header[0], '#');
  EXPECT_EQ(first.substr(0, 12), "1.234567891 ");
}

TEST(Tum, MalformedLineNamesFileAndLine) {
  const auto file = std::filesystem::temp_directory_path() / "slopenav_test_tum_bad.txt";
  std::ofstream(file) << "# header\n1.0 0 0 0 0 0 0 1\n2.0 0 0\n";
  try {
    readTum(file);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":3"), std::string::npos) << e.what();
  }
}
