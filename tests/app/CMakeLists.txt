fivrs_add_test(test_main_window SOURCES test_main_window.cpp LIBS fivrs_app GUI)
fivrs_add_test(test_dicom_browser SOURCES test_dicom_browser.cpp LIBS fivrs_app GUI)
fivrs_add_test(test_drill_sound_player SOURCES test_drill_sound_player.cpp LIBS fivrs_app)
fivrs_add_test(test_drill_session SOURCES test_drill_session.cpp LIBS fivrs_app GUI)
# A session with an OpenHaptics device, through the stand-in libHD.so of tests/devices.
fivrs_add_test(test_drill_session_haptic SOURCES test_drill_session_haptic.cpp LIBS fivrs_drilling fivrs_standin_hd)
target_compile_definitions(test_drill_session_haptic PRIVATE FIVRS_STANDIN_HD="$<TARGET_FILE:fivrs_standin_hd>")
# fivrs-cli drill / replay / render --carve, in-process (the CLI's command library).
fivrs_add_test(test_cli_drill SOURCES test_cli_drill.cpp LIBS fivrs_cli_commands nlohmann_json::nlohmann_json GUI)
# fivrs-cli study over three recorded sessions, in-process.
fivrs_add_test(test_cli_study SOURCES test_cli_study.cpp LIBS fivrs_cli_commands nlohmann_json::nlohmann_json)
# fivrs-cli reference and metrics --reference on drilled blocks and on ear3, in-process.
fivrs_add_test(test_cli_reference SOURCES test_cli_reference.cpp LIBS fivrs_cli_commands nlohmann_json::nlohmann_json)
fivrs_add_test(test_metrics_dock SOURCES test_metrics_dock.cpp LIBS fivrs_app GUI)
fivrs_add_test(test_run_responsively SOURCES test_run_responsively.cpp LIBS fivrs_app GUI)
# Replay: the incremental carving against removedMaskAt, headless; the Recordings dock under Xvfb.
fivrs_add_test(test_replay_model SOURCES test_replay_model.cpp LIBS fivrs_app)
fivrs_add_test(test_recordings_dock SOURCES test_recordings_dock.cpp LIBS fivrs_app GUI)
# The immersive session: protocol, command line and HUD headless; the process under supervision
# (window and HMD outputs, crash and hang detection) under Xvfb.
fivrs_add_test(test_session_protocol SOURCES session/test_session_protocol.cpp LIBS fivrs_session)
fivrs_add_test(test_session_supervisor SOURCES session/test_session_supervisor.cpp LIBS fivrs_app GUI)
target_compile_definitions(test_session_supervisor PRIVATE FIVRS_SESSION_BIN="$<TARGET_FILE:fivrs-session>")
add_dependencies(test_session_supervisor fivrs-session)
fivrs_add_test(test_session_dock SOURCES session/test_session_dock.cpp LIBS fivrs_app GUI)
target_compile_definitions(test_session_dock PRIVATE FIVRS_SESSION_BIN="$<TARGET_FILE:fivrs-session>")
add_dependencies(test_session_dock fivrs-session)
fivrs_add_test(test_calibration SOURCES session/test_calibration.cpp LIBS fivrs_session)
fivrs_add_test(test_session_eyetracking SOURCES session/test_session_eyetracking.cpp LIBS fivrs_app GUI)
target_compile_definitions(test_session_eyetracking PRIVATE FIVRS_SESSION_BIN="$<TARGET_FILE:fivrs-session>"
  FIVRS_PUPIL_STANDIN="${FIVRS_SOURCE_DIR}/tests/plugins/pupil_standin.py")
add_dependencies(test_session_eyetracking fivrs-session)
# Pupil's HMD calibration from the session, against the stand-in that checks it (~80 s).
fivrs_add_test(test_session_pupil_calibration SOURCES session/test_session_pupil_calibration.cpp LIBS fivrs_io_recording GUI)
target_compile_definitions(test_session_pupil_calibration PRIVATE FIVRS_SESSION_BIN="$<TARGET_FILE:fivrs-session>"
  FIVRS_PUPIL_STANDIN="${FIVRS_SOURCE_DIR}/tests/plugins/pupil_standin.py")
add_dependencies(test_session_pupil_calibration fivrs-session)
set_tests_properties(test_session_pupil_calibration PROPERTIES RUN_SERIAL TRUE TIMEOUT 400)
# The drill sound: the source sample by sample (no audio device), mute through the dock and the protocol.
fivrs_add_test(test_drill_sound_source SOURCES test_drill_sound_source.cpp LIBS fivrs_drilling)
fivrs_add_test(test_session_sound SOURCES session/test_session_sound.cpp LIBS fivrs_app GUI)
target_compile_definitions(test_session_sound PRIVATE FIVRS_SESSION_BIN="$<TARGET_FILE:fivrs-session>")
add_dependencies(test_session_sound fivrs-session)
set_tests_properties(test_session_sound PROPERTIES RUN_SERIAL TRUE)
fivrs_add_test(test_session_outputs SOURCES session/test_session_outputs.cpp LIBS fivrs_app GUI)
target_compile_definitions(test_session_outputs PRIVATE FIVRS_SESSION_BIN="$<TARGET_FILE:fivrs-session>")
add_dependencies(test_session_outputs fivrs-session)
# The tests that launch fivrs-session processes render full frames on the software renderer:
# run alone, so their timing checks (heartbeat silence, detection within 2 s) measure the session
# and not a machine saturated by other render tests.
set_tests_properties(test_session_supervisor test_session_dock test_session_eyetracking test_session_outputs
                     PROPERTIES RUN_SERIAL TRUE)
# The PACS dock against a real Orthanc (tests/support/OrthancServer.h), under Xvfb.
find_package(Qt6 6.4 REQUIRED COMPONENTS Network)
fivrs_add_test(test_pacs_panel SOURCES pacs/test_pacs_panel.cpp LIBS fivrs_pacs_ui fivrs_io Qt6::Network GUI)
set_tests_properties(test_pacs_panel PROPERTIES RUN_SERIAL TRUE)
# The Segment editor dock in the main window on the real CT (Xvfb).
fivrs_add_test(test_segment_editor_panel SOURCES editor/test_segment_editor_panel.cpp LIBS fivrs_app GUI)
# The session report and the removed-volume view on real recordings; the PDF read back with
# poppler-utils (pdftoppm, pdftotext) as a person would look at it. Under Xvfb (the pictures).
fivrs_add_test(test_session_report SOURCES report/test_session_report.cpp LIBS fivrs_report fivrs_io fivrs_sim GUI)
# The instructor's mirror, message and pause: the shared-memory transport headless; the Session
# dock's panel on a supervised fivrs-session under Xvfb.
fivrs_add_test(test_mirror_frame SOURCES session/test_mirror_frame.cpp LIBS fivrs_session_control)
fivrs_add_test(test_session_instructor SOURCES session/test_session_instructor.cpp LIBS fivrs_app GUI)
target_compile_definitions(test_session_instructor PRIVATE FIVRS_SESSION_BIN="$<TARGET_FILE:fivrs-session>")
add_dependencies(test_session_instructor fivrs-session)
set_tests_properties(test_session_instructor PROPERTIES RUN_SERIAL TRUE)
