# Plugins (ARCHITECTURE.md: plugins/ -> plugin interfaces only). fivrs_eyetracking: the
# eye-tracker interface (EyeTracker.h, header-only, what a plugin builds against) and the loader
# the host links; the plugins themselves are Qt plugins (MODULE libraries) written to
# ${CMAKE_BINARY_DIR}/plugins, the one folder the loader looks in (<bin>/../plugins).
set(FIVRS_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)

add_library(fivrs_eyetracking_interface INTERFACE)
fivrs_module_headers(fivrs_eyetracking_interface plugins)
# Gaze samples and their queue are the simulation's stream types (header-only for a plugin).
target_link_libraries(fivrs_eyetracking_interface INTERFACE Qt6::Core fivrs_sim_streams)

add_library(fivrs_eyetracking STATIC EyeTracker.h EyeTrackerLoader.cpp EyeTrackerLoader.h)
target_link_libraries(fivrs_eyetracking PUBLIC fivrs_eyetracking_interface)

add_subdirectory(pupil)
