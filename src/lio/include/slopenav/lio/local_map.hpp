#pragma once
// The odometry's map: world-frame points in an incremental kd-tree, downsampled on the tree, and
// limited to a cube that follows the sensor (FAST-LIO2's local map).
//
// The cube is axis-aligned. When the sensor comes within move_threshold * detection_range of a
// face, the cube slides along that axis in the direction of that face by
// max((side - 2 * move_threshold * detection_range) / 2 * 0.9, (move_threshold - 1) *
// detection_range) (at most side - 2 * move_threshold * detection_range, so that it never
// oscillates between two faces), and the slab it vacates on the opposite side is box-deleted from the tree.
// So the map never holds more than one cube of points, however long the flight. A sensor
// found outside the cube altogether (a relocalisation jump) re-centres it and clears the map.

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/kdtree/incremental_kdtree.hpp"

namespace slopenav::lio {

struct LocalMapConfig {
  /// Voxel of the on-tree downsampling, m (FAST-LIO2's filter_size_map).
  double insert_voxel = 0.5;
  /// Side of the local map cube, m.
  double cube_side = 300.0;
  /// Range beyond which the sensor sees nothing useful, m (Mid-360: 40 m at 10 %, 70 m at 80 %
  /// reflectivity).
  double detection_range = 70.0;
  /// The cube moves when the sensor is within this many detection ranges of a face (> 1).
  double move_threshold = 1.5;

  /// Reads the `map` section of lio.yaml; rejects a cube too small to hold the sensor's view
  /// with the margin (side <= 2 * move_threshold * detection_range).
  static LocalMapConfig fromYaml(const ConfigNode& node);
};

/// Map points found near each point of a scan (up to `stride` per point), e.g. by the
/// registration's nearest-neighbour searches; lets insert() skip points it would discard anyway.
struct ScanNeighbours {
  int stride = 5;
  std::vector<Vec3f> points;         ///< stride slots per scan point
  std::vector<std::uint8_t> counts;  ///< how many slots of each scan point are used

  void reset(std::size_t scan_size) {
    points.resize(scan_size * static_cast<std::size_t>(stride));
    counts.assign(scan_size, 0);
  }
};

class LocalMap {
 public:
  explicit LocalMap(const LocalMapConfig& config = {}, const kdtree::KdTreeConfig& tree_config = {});

  bool empty() const { return tree_.size() == 0; }
  std::size_t size() const { return tree_.size(); }
  const kdtree::IncrementalKdTree& tree() const { return tree_; }

  /// Adds world points with on-tree downsampling (the first call also centres the cube on the
  /// sensor, if followSensor() was never called). Points outside the cube are not added. With
  /// `known` (neighbours of each point, still in the map), a point whose voxel already holds a
  /// known neighbour nearer the voxel's centre is skipped without searching the tree: the
  /// downsampling would discard it anyway (FAST-LIO2 saves its map update time the same way).
  void insert(const std::vector<Vec3f>& world_points, const ScanNeighbours* known = nullptr);

  /// Slides the cube so that it keeps `sensor_position` away from its faces; returns the number
  /// of map points deleted from the vacated slabs. The first call centres the cube.
  std::size_t followSensor(const Vec3& sensor_position);

  /// The current cube (empty before the first followSensor()/insert()).
  const Eigen::AlignedBox3d& cube() const { return cube_; }
  std::size_t moves() const { return moves_; }

 private:
  LocalMapConfig config_;
  kdtree::IncrementalKdTree tree_;
  Eigen::AlignedBox3d cube_;
  std::vector<Vec3f> inside_;  // points of an insert() that lie in the cube
  std::size_t moves_ = 0;
};

}  // namespace slopenav::lio
