# The simulation's streams: plain structs and lock-free rings shared by the simulation thread and
# its readers (recorder, views, audio, devices, eye-tracker plugins). No Qt, no VTK.
add_library(fivrs_sim_streams STATIC
  Burr.cpp Burr.h Pose.cpp Pose.h PoseGlm.h DrillInput.h
  SimulationOutput.cpp SimulationOutput.h SimulationChannel.cpp SimulationChannel.h
  SpscRing.h LatestValue.h GazeSample.h GazeQueue.h)
fivrs_module_headers(fivrs_sim_streams sim/streams)
# Plugins (shared modules) include these types.
set_target_properties(fivrs_sim_streams PROPERTIES POSITION_INDEPENDENT_CODE ON)
# GLM for the quaternion math (header-only; Debian libglm-dev).
find_package(glm REQUIRED CONFIG)
target_link_libraries(fivrs_sim_streams PUBLIC fivrs_core glm::glm Threads::Threads)
