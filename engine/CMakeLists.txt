# One drilling session below the fronts (ARCHITECTURE.md): simulation, haptic thread, channels,
# recorder and the rules they share. Plain C++ and threads; no Qt widgets, no VTK.
add_library(fivrs_engine STATIC DrillEngine.cpp DrillEngine.h)
fivrs_module_headers(fivrs_engine engine)
target_link_libraries(fivrs_engine PUBLIC fivrs_core fivrs_sim fivrs_sim_streams fivrs_io_recording PRIVATE fivrs_io_replay)
