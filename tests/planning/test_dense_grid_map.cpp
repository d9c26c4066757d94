// The test map itself: its scattered inflation must equal the definition, cell by cell.

#include <gtest/gtest.h>

#include <limits>

#include "test_maps.hpp"

using namespace slopenav;
using namespace slopenav::planning::testing;
using mapping::Inflation;
using mapping::Occupancy;

TEST(DenseGridMap, InflationAndFrontiersMatchTheirDefinitions) {
  Rng rng(4);
  const double res = 0.1, r_occ = 0.3, r_unk = 0.2;
  for (int trial = 0; trial < 3; ++trial) {
    DenseGridMap map = randomObstacleMap(rng, Vec3i(16, 14, 12), res, 4, 1, 2);
    map.updateDerived(r_occ, r_unk);
    const Vec3i lo = map.minIndex(), hi = map.maxIndex();
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Vec3i c(x, y, z);
          // Gather over a margin beyond the window, where every cell is Unknown.
          double d_occ = std::numeric_limits<double>::infinity(), d_unk = d_occ;
          for (int k = lo.z() - 4; k <= hi.z() + 4; ++k)
            for (int j = lo.y() - 4; j <= hi.y() + 4; ++j)
              for (int i = lo.x() - 4; i <= hi.x() + 4; ++i) {
                const Vec3i o(i, j, k);
                const double d = (o - c).cast<double>().norm() * res;
                if (map.occupancy(o) == Occupancy::Occupied) d_occ = std::min(d_occ, d);
                if (map.occupancy(o) == Occupancy::Unknown) d_unk = std::min(d_unk, d);
              }
          const Inflation expected = d_occ <= r_occ + 1e-9   ? Inflation::Occupied
                                     : d_unk <= r_unk + 1e-9 ? Inflation::Unknown
                                                             : Inflation::None;
          ASSERT_EQ(map.inflation(c), expected) << c.transpose();
          bool free_near = false;
          for (int k = -1; k <= 1; ++k)
            for (int j = -1; j <= 1; ++j)
              for (int i = -1; i <= 1; ++i) free_near |= map.occupancy(c + Vec3i(i, j, k)) == Occupancy::Free;
          ASSERT_EQ(map.isFrontier(c), map.occupancy(c) == Occupancy::Unknown && free_near);
        }
  }
  // Outside the window: Unknown, Unknown Inflation, never a frontier.
  DenseGridMap map(Vec3i(0, 0, 0), Vec3i(4, 4, 4), res);
  map.fill(Occupancy::Free);
  map.updateDerived(r_occ, r_unk);
  EXPECT_EQ(map.occupancy(Vec3i(-1, 0, 0)), Occupancy::Unknown);
  EXPECT_EQ(map.inflation(Vec3i(4, 0, 0)), Inflation::Unknown);
  EXPECT_FALSE(map.isFrontier(Vec3i(0, -1, 0)));
}
