# Drilling physics, haptics math and metrics: plain C++ on the core model. No widgets, no VTK.
find_package(Threads REQUIRED)
add_library(fivrs_sim STATIC
  Burr.cpp Pose.cpp SimulationOutput.cpp SimulationChannel.cpp SimulationPublisher.cpp
  MaterialGrid.cpp SphereShell.cpp BurrContact.cpp ShaftCollision.cpp CriticalProximity.cpp
  StrokeHistory.cpp DrillSimulation.cpp SimulationThread.cpp Scenario.cpp ScenarioRunner.cpp OccupancyMirror.cpp
  DrillSoundSynth.cpp
  SessionMetrics.cpp MotionAnalysis.cpp MetricsExport.cpp
  GazeAnalysis.cpp GazeExport.cpp)
target_link_libraries(fivrs_sim PUBLIC fivrs_core Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
