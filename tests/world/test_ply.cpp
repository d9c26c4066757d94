#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "slopenav/world/ply.hpp"

using namespace slopenav;
using namespace slopenav::world;

TEST(Ply, HeaderCountsMatchTheBinaryBody) {
  World w;
  TriangleMesh m;
  m.kind = ObjectKind::Net;
  m.vertices = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(1, 1, 0), Vec3f(0, 1, 0)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  w.meshes.push_back(m);
  Curve c;
  c.kind = ObjectKind::WireRope;
  c.points = {{Vec3f(0, 0, 1), 0.01f}, {Vec3f(2, 0, 1), 0.01f}, {Vec3f(4, 1, 1), 0.01f}};
  w.curves.push_back(c);
  WalkingPersonSpec person;
  person.path = {Vec3(5, 5, 0)};
  w.actors.push_back(WalkingPerson(person));

  const auto file = std::filesystem::temp_directory_path() / "slopenav_test_world.ply";
  writePly(w, file);
  std::ifstream in(file, std::ios::binary);
  ASSERT_TRUE(in);
  std::string line;
  std::size_t vertices = 0, faces = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "ply");
  std::getline(in, line);
  EXPECT_EQ(line, "format binary_little_endian 1.0");
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string word, element;
    s >> word;
    if (word == "element") {
      std::size_t n = 0;
      s >> element >> n;
      (element == "vertex" ? vertices : faces) = n;
    }
  }
  ASSERT_EQ(line, "end_header");
  const auto header_end = static_cast<std::size_t>(in.tellg());
  // 2 quad triangles; 2 tube segments of 6 sides (12 triangles, 12 vertices each); the person:
  // 4 tubes and a head octahedron (8 triangles, 6 vertices).
  EXPECT_EQ(vertices, 4u + 2 * 12 + 4 * 12 + 6);
  EXPECT_EQ(faces, 2u + 2 * 12 + 4 * 12 + 8);
  EXPECT_EQ(std::filesystem::file_size(file), header_end + vertices * 12 + faces * 16);
  in.seekg(static_cast<std::streamoff>(header_end + vertices * 12));
  for (std::size_t f = 0; f < faces; ++f) {
    char record[16];
    in.read(record, 16);
    ASSERT_EQ(record[0], 3);
    for (int k = 0; k < 3; ++k) {
      std::int32_t index = 0;
      std::memcpy(&index, record + 1 + 4 * k, 4);
      ASSERT_GE(index, 0);
      ASSERT_LT(static_cast<std::size_t>(index), vertices);
    }
    if (f < 2) {
      const auto color = colorOf(ObjectKind::Net);
      EXPECT_EQ(std::memcmp(record + 13, color.data(), 3), 0);
    }
  }
  std::filesystem::remove(file);
  EXPECT_THROW(writePly(w, "/nonexistent-folder/x.ply"), std::runtime_error);
}
