# Skill metrics (motion, removal, gaze fixations and blinks) from the simulation's streams, live
# or read back from a recording. Plain C++: no Qt, no VTK.
add_library(fivrs_sim_metrics STATIC
  SessionMetrics.cpp SessionMetrics.h MotionAnalysis.cpp MotionAnalysis.h MetricsVec.h
  MetricsExport.cpp GazeAnalysis.cpp GazeAnalysis.h GazeExport.cpp GazeExport.h
  ScalarMetrics.cpp ScalarMetrics.h FinalProduct.cpp FinalProduct.h)
fivrs_module_headers(fivrs_sim_metrics sim/metrics)
target_link_libraries(fivrs_sim_metrics PUBLIC fivrs_core fivrs_sim_streams
  PRIVATE nlohmann_json::nlohmann_json)
