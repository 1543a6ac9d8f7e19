# Session recorder and reader (io/recording): round trip across batch files, metadata, never
# overwrite, unwritable folder, disk full (RLIMIT_FSIZE in a child), SIGKILL in a child, and an
# h5py check of the schema. The binary is its own child process (RecordingTest.h).
fivrs_add_test(test_recording
  SOURCES RecordingTest.h RecordingTestUtil.h SyntheticSession.h SyntheticSession.cpp
          test_recording_main.cpp test_recording_roundtrip.cpp test_recording_failures.cpp
          test_recording_crash.cpp test_recording_storage.cpp
  LIBS fivrs_io_recording)
target_compile_definitions(test_recording PRIVATE FIVRS_RECORDING_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(test_recording PROPERTIES TIMEOUT 240)

# The schema as h5py sees it (python3-h5py, python3-numpy from Debian).
add_test(NAME test_recording_schema_h5py
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_recording.py --writer $<TARGET_FILE:test_recording>)

# Storage measurements behind StorageLayout's defaults and the SWMR choice (not a test):
#   build/tests/recording_probe compression | kill swmr|flush N
add_executable(recording_probe recording_probe.cpp SyntheticSession.cpp)
target_link_libraries(recording_probe PRIVATE fivrs_io_recording)
target_include_directories(recording_probe PRIVATE ${FIVRS_SOURCE_DIR}/tests)
set_target_properties(recording_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# Eye-tracker samples in the recording (/gaze_data): batch files, late samples, the metrics' gaze.
fivrs_add_test(test_gaze_recording
  SOURCES test_gaze_recording.cpp SyntheticSession.h SyntheticSession.cpp
  LIBS fivrs_io_recording fivrs_io_replay)
# ... as h5py and `fivrs-cli metrics --json` see them.
add_test(NAME test_gaze_recording_h5py
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_recording.py
          --gaze-writer $<TARGET_FILE:test_gaze_recording> --cli $<TARGET_FILE:fivrs-cli>)

# Gaze on segments through the recorded segmentation camera (/vision_data): frames in the file of
# their time, wrong sizes dropped, fixation segments and dwell across rotations, a killed recorder.
fivrs_add_test(test_gaze_segments
  SOURCES test_gaze_segments.cpp SyntheticSession.h SyntheticSession.cpp
  LIBS fivrs_io_recording fivrs_io_replay)
target_compile_definitions(test_gaze_segments PRIVATE FIVRS_RECORDING_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(test_gaze_segments PROPERTIES TIMEOUT 120)
# ... /vision_data as h5py sees it, and `fivrs-cli metrics --json` with segments and dwell.
add_test(NAME test_gaze_segments_h5py
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_recording.py
          --vision-writer $<TARGET_FILE:test_gaze_segments> --cli $<TARGET_FILE:fivrs-cli>)

# The FIVRS v3 fields (/metadata_v3, voxel_color) of the recorder's files, read back with HDF5.
fivrs_add_test(test_recording_v3
  SOURCES test_recording_v3.cpp SyntheticSession.h SyntheticSession.cpp
  LIBS fivrs_io_recording)

# The v3 ground truth end to end: recorded depth reprojected through the recorded intrinsics,
# extrinsic and camera pose lands on the recorded segmentation (the recording cameras, Xvfb).
fivrs_add_test(test_recording_reprojection SOURCES test_recording_reprojection.cpp
  LIBS fivrs_io_recording fivrs_vtk GUI)

# critical_distance: a row per drill state across batch files, read back by the session reader.
fivrs_add_test(test_critical_distance_recording
  SOURCES test_critical_distance_recording.cpp SyntheticSession.h SyntheticSession.cpp
  LIBS fivrs_io_recording)
