slopenav_module(lio
  SOURCES so3.cpp navigation_state.cpp imu_propagation.cpp static_initializer.cpp scan_points.cpp
          scan_undistortion.cpp voxel_downsampler.cpp plane_fit.cpp local_map.cpp iterated_update.cpp
          lio_config.cpp tum_trajectory.cpp lidar_inertial_odometry.cpp
  DEPS slopenav::common slopenav::msgs slopenav::kdtree)
