#include <fmt/format.h>

#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/ros/stack_adapter.hpp"
#include "slopenav/ros/transport.hpp"

namespace slopenav::ros {

namespace {

// The scan pattern of lidar.yaml's `pattern` section (the rest of the file is the simulator's).
std::shared_ptr<const msgs::BeamPattern> patternOf(const std::filesystem::path& config_dir) {
  const ConfigNode lidar = ConfigNode::loadFile(config_dir / "lidar.yaml");
  return std::make_shared<msgs::Mid360Pattern>(msgs::Mid360PatternConfig::fromYaml(lidar.child("pattern")));
}

class AdapterPort final : public StackPort {
 public:
  AdapterPort(const std::filesystem::path& dir, OutputSink& sink, PortLog log)
      : config_(RosConfig::load(dir)),
        adapter_(nav::NavConfig::load(dir), config_, patternOf(dir), sink,
                 Logger([log](LogLevel level, const std::string& m) { log(level == LogLevel::Warn, m); })) {
    inputs_ = {config_.topics.lidar, config_.topics.imu, config_.topics.rc, config_.topics.joy, config_.topics.state,
               config_.lidar.input == LidarInput::PointCloud2, config_.rc.source == RcSource::Joy};
  }
  const Inputs& inputs() const override { return inputs_; }
  std::int64_t setpointPeriodNs() const override { return periodOf(config_.autopilot.setpoint_rate_hz); }
  void tick(std::int64_t now) override { adapter_.tick(now); }
  std::int64_t lastTick() const override { return adapter_.lastTick(); }
  void on(const std::string&, const livox_ros_driver2::CustomMsg& m) override { adapter_.onLidar(m); }
  void on(const std::string&, const sensor_msgs::PointCloud2& m) override { adapter_.onPointCloud(m); }
  void on(const std::string&, const sensor_msgs::Imu& m) override { adapter_.onImu(m); }
  void on(const std::string&, const mavros_msgs::RCIn& m) override { adapter_.onRc(m); }
  void on(const std::string&, const sensor_msgs::Joy& m) override { adapter_.onJoy(m); }
  void on(const std::string&, const mavros_msgs::State& m) override { adapter_.onState(m); }
  void on(const std::string&, const nav_msgs::Odometry&) override {}
  std::string statsJson() const override {
    const AdapterStats& s = adapter_.stats();
    const StreamingSummary& l = s.frame_to_command_ms;
    return fmt::format(
        "{{\"lidar_frames\": {}, \"imu_samples\": {}, \"rc_messages\": {}, \"setpoints\": {}, "
        "\"setpoints_withheld_manual\": {}, \"frame_to_command_ms\": {{\"count\": {}, \"median\": {}, \"p99\": {}}}, "
        "\"lio_scan_ms_median\": {}, \"map_ms_median\": {}, \"mpc_ms_median\": {}}}",
        s.lidar_frames, s.imu_samples, s.rc_messages, s.setpoints, s.setpoints_withheld, l.count(),
        l.count() ? l.quantile(0.5) : 0.0, l.count() ? l.quantile(0.99) : 0.0,
        adapter_.stack().timings().lio_scan.quantile(0.5), adapter_.stack().timings().map.quantile(0.5),
        adapter_.stack().timings().mpc.quantile(0.5));
  }

 private:
  RosConfig config_;
  StackAdapter adapter_;
  Inputs inputs_;
};

}  // namespace

std::unique_ptr<StackPort> makeStackPort(const std::string& config_dir, OutputSink& sink, PortLog log) {
  return std::make_unique<AdapterPort>(config_dir, sink, std::move(log));
}

}  // namespace slopenav::ros
