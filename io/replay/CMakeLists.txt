# Recordings read back: the anatomy carved as the session left it, the session's metrics, and
# what the trainee looked at (gaze to segment through the recorded segmentation frames).
add_library(fivrs_io_replay STATIC
  ReplayCarving.cpp ReplayCarving.h
  RecordingMetrics.cpp RecordingMetrics.h
  GazeSegmentation.cpp GazeSegmentation.h
  ExpertReference.cpp ExpertReference.h)
fivrs_module_headers(fivrs_io_replay io/replay)
target_link_libraries(fivrs_io_replay PUBLIC fivrs_io_recording fivrs_io fivrs_sim_metrics)
