#pragma once
// The safe read pattern for a real-time process: the map updates at 30 Hz in one thread while
// the planner reads it at 100 Hz in another.
//
//   SharedMap map(config);
//   // mapping thread
//   map.insertFrame(frame, pattern);              // exclusive: waits for the open views
//   // planner thread, each tick
//   {
//     const auto view = map.read();               // shared: many readers at once
//     plan(view.map());                           // a consistent map, one frame at a time
//   }                                             // release before the tick ends
//
// Writers have priority: once insertFrame waits, new views wait behind it (a plain
// std::shared_mutex may prefer readers and starve the writer of a busy planner). So a reader
// waits at most for one frame update (update_ms_p99 in docs/mapping.md) plus the views already
// open, and the writer waits only for the views already open. Readers should release their view
// before their tick ends. In simulation everything steps in one thread and the plain
// OccupancyMap is enough.

#include <mutex>
#include <shared_mutex>

#include "slopenav/mapping/occupancy_map.hpp"

namespace slopenav::mapping {

class SharedMap {
 public:
  /// A shared lock on the map for as long as it lives.
  class ReadView {
   public:
    const OccupancyMap& map() const { return *map_; }
    const MapQuery& query() const { return *map_; }

   private:
    friend class SharedMap;
    ReadView(std::mutex& gate, std::shared_mutex& mutex, const OccupancyMap& map)
        : lock_(passGate(gate, mutex)), map_(&map) {}
    static std::shared_lock<std::shared_mutex> passGate(std::mutex& gate, std::shared_mutex& mutex) {
      const std::lock_guard wait_for_writers(gate);
      return std::shared_lock(mutex);
    }
    std::shared_lock<std::shared_mutex> lock_;
    const OccupancyMap* map_;
  };

  explicit SharedMap(const MapConfig& config = {}) : map_(config) {}

  FrameStats insertFrame(const msgs::RegisteredFrame& frame, const msgs::BeamPattern& pattern) {
    const std::unique_lock lock = exclusive();
    return map_.insertFrame(frame, pattern);
  }
  void reset(const Vec3& center) {
    const std::unique_lock lock = exclusive();
    map_.reset(center);
  }

  ReadView read() const { return ReadView(gate_, mutex_, map_); }

 private:
  // Holding the gate while waiting keeps new readers out, so the open views drain.
  std::unique_lock<std::shared_mutex> exclusive() {
    const std::lock_guard keep_new_readers_out(gate_);
    return std::unique_lock(mutex_);
  }

  mutable std::mutex gate_;
  mutable std::shared_mutex mutex_;
  OccupancyMap map_;
};

}  // namespace slopenav::mapping
