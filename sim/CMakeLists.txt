# Drilling physics and haptics math: plain C++ on the core data. No Qt, no widgets, no VTK.
# streams/: what the simulation publishes and reads (poses, burrs, drill input, removal and
# critical events, gaze samples, the lock-free rings): the recorder, the devices and the
# eye-tracker plugins use these without the physics. metrics/: skill metrics computed from
# those streams, live or from a recording.
find_package(Threads REQUIRED)
add_subdirectory(streams)
add_subdirectory(metrics)

add_library(fivrs_sim STATIC
  SimulationPublisher.cpp
  MaterialGrid.cpp SphereShell.cpp BurrContact.cpp ShaftCollision.cpp CriticalProximity.cpp CriticalDistanceField.cpp
  StrokeHistory.cpp DrillSimulation.cpp SimulationThread.cpp Scenario.cpp ScenarioRunner.cpp OccupancyMirror.cpp
  DrillSoundSynth.cpp
  CtMaterials.cpp CtMaterials.h BoneDensity.cpp BoneDensity.h ThermalModel.cpp ThermalModel.h)
fivrs_module_headers(fivrs_sim sim)
target_link_libraries(fivrs_sim PUBLIC fivrs_core fivrs_sim_streams Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
