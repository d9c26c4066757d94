slopenav_module(sim
  SOURCES faults.cpp scenario.cpp scenario_geometry.cpp simulator.cpp recording.cpp unassisted_flight.cpp
  DEPS slopenav::world slopenav::vehicle)
