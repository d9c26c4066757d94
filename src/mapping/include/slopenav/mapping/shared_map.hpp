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
//   // or, in a loop that must never wait (a control tick that keeps its last plan instead)
//   if (const auto view = map.tryRead()) plan(view->map());
//
// Writers have priority: once insertFrame waits, new views wait behind it (a plain
// std::shared_mutex may prefer readers and starve the writer of a busy planner). So a reader
// waits at most for one frame update (update_ms_p99 in docs/mapping.md; a fresh map's first
// frames take several times longer) plus the views already open, and the writer waits only for
// the views already open. tryRead never waits: it gives no view while a frame is inserted or
// waits to be. Readers should release their view before their tick ends. In simulation
// everything steps in one thread and the plain OccupancyMap is enough.

#include <mutex>
#include <optional>
#include <shared_mutex>
#include <utility>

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
        : ReadView(passGate(gate, mutex), map) {}
    ReadView(std::shared_lock<std::shared_mutex> lock, const OccupancyMap& map)
        : lock_(std::move(lock)), map_(&map) {}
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
  /// A view now, or none while a frame is being inserted or waits for the open views (the writer
  /// keeps its priority) and, for an instant, while another reader passes the gate; never waits.
  std::optional<ReadView> tryRead() const {
    std::unique_lock gate(gate_, std::try_to_lock);
    if (!gate.owns_lock()) return std::nullopt;
    std::shared_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return std::nullopt;
    return ReadView(std::move(lock), map_);
  }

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
