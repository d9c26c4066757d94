#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::msgs {

Pose RegisteredFrame::sensorPoseAt(TimeNs t) const { return poseAt(sensor_trajectory, t); }

}  // namespace slopenav::msgs
