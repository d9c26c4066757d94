slopenav_test(test_world
  SOURCES
    test_actors.cpp
    test_distance.cpp
    test_mid360_sensor.cpp
    test_ply.cpp
    test_scenarios.cpp
    test_scene.cpp
    test_solids.cpp
    test_world_generator.cpp
  DEPS slopenav::world)
