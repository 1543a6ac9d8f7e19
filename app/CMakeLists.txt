# The fronts: thin mains on the shared libraries.
add_subdirectory(drilling)
add_subdirectory(pacs)
add_subdirectory(editor)
add_subdirectory(report)
add_subdirectory(cli)

# The Metrics dock's plots.
find_package(Qt6 6.4 REQUIRED COMPONENTS Charts)

# The main window is a library so tests drive it without starting the executable.
add_library(fivrs_app STATIC
  MainWindow.cpp MainWindow.h
  AboutDialog.cpp AboutDialog.h
  BackgroundLoader.cpp BackgroundLoader.h
  RunResponsively.cpp RunResponsively.h
  DicomBrowserDock.cpp DicomBrowserDock.h
  DrillDock.cpp DrillDock.h
  MainWindowDrilling.cpp
  MetricsDock.cpp MetricsDock.h MetricsCharts.cpp MetricsCharts.h
  ReplayCarver.cpp ReplayCarver.h ReplayModel.cpp ReplayModel.h ForcePlot.cpp ForcePlot.h
  RecordingsDock.cpp RecordingsDock.h RecordingsDockOpen.cpp
  SessionSupervisor.cpp SessionSupervisor.h SessionDock.cpp SessionDock.h
  InstructorPanel.cpp InstructorPanel.h CriticalDistanceLabel.h)
fivrs_module_headers(fivrs_app app)
target_link_libraries(fivrs_app PUBLIC fivrs_report fivrs_drilling fivrs_io fivrs_model fivrs_widgets fivrs_sim fivrs_sim_metrics fivrs_devices fivrs_io_replay fivrs_pacs_ui fivrs_editor_ui)
target_link_libraries(fivrs_app PUBLIC Qt6::Charts)
target_compile_definitions(fivrs_app PRIVATE
  FIVRS_VERSION="${PROJECT_VERSION}"
  FIVRS_ITK_VERSION="${ITK_VERSION}"
  FIVRS_DCMTK_VERSION="${DCMTK_VERSION}"
  FIVRS_HDF5_VERSION="${HDF5_VERSION}")

# The supervision protocol between the workstation and fivrs-session (local socket), and the
# session's command line, which the workstation launches it with.
find_package(Qt6 6.4 REQUIRED COMPONENTS Network)
add_library(fivrs_session_control STATIC
  session/ControlProtocol.cpp session/ControlProtocol.h session/ControlChannel.cpp session/ControlChannel.h
  session/SessionOptions.cpp session/SessionOptions.h
  session/MirrorFrame.cpp session/MirrorFrame.h)
fivrs_module_headers(fivrs_session_control app/session)
target_link_libraries(fivrs_session_control PUBLIC Qt6::Core Qt6::Network fivrs_sim_streams fivrs_io_recording)
target_link_libraries(fivrs_app PUBLIC fivrs_session_control)

# fivrs-session: the immersive session process on the same drilling, rendering and recording code.
add_library(fivrs_session STATIC
  session/SessionHud.cpp session/SessionHud.h
  session/SessionOutput.cpp session/SessionOutput.h
  session/ImmersiveSession.cpp session/ImmersiveSession.h
  session/CalibrationSequence.cpp session/CalibrationSequence.h
  session/EyeTrackingSession.cpp session/EyeTrackingSession.h
  session/InstructorLink.cpp session/InstructorLink.h)
# The session process links the drilling session, the views and the protocol: no main window, no docks.
target_link_libraries(fivrs_session PUBLIC fivrs_drilling fivrs_session_control fivrs_io fivrs_eyetracking)
add_executable(fivrs-session session/main.cpp)
target_link_libraries(fivrs-session PRIVATE fivrs_session)
# Loaded at run time from build/plugins (--eye-tracker pupil://...): built with the session.
add_dependencies(fivrs-session fivrs_eyetracker_pupil)
target_compile_definitions(fivrs-session PRIVATE FIVRS_VERSION="${PROJECT_VERSION}")

add_executable(fivrs main.cpp)
target_link_libraries(fivrs PRIVATE fivrs_app)
target_compile_definitions(fivrs PRIVATE FIVRS_VERSION="${PROJECT_VERSION}")
