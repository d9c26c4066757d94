slopenav_module(world
  SOURCES
    actors.cpp
    distance.cpp
    generation.cpp
    geometry.cpp
    mid360_sensor.cpp
    ply.cpp
    scenario_world.cpp
    scene.cpp
    solids.cpp
    structures.cpp
    terrain_field.cpp
    vegetation.cpp
    world_generator.cpp
    world_spec.cpp
  DEPS slopenav::msgs embree)
