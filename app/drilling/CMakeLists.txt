# The Qt side of a drilling session, shared by the workstation and fivrs-session: the session over
# the engine (display-rate drain, messages, recording settings), its devices, the drill sound, and
# the drill drawn in a view. No main window, no docks.
find_package(Qt6 6.4 REQUIRED COMPONENTS Multimedia)
add_library(fivrs_drilling STATIC
  DrillSession.cpp DrillSession.h
  DrillDevices.cpp DrillDevices.h
  DrillSoundPlayer.cpp DrillSoundPlayer.h
  DrillSoundSource.cpp DrillSoundSource.h
  CameraFrame.cpp CameraFrame.h)
fivrs_module_headers(fivrs_drilling app/drilling)
target_link_libraries(fivrs_drilling PUBLIC fivrs_engine fivrs_model fivrs_widgets fivrs_devices fivrs_vtk Qt6::Multimedia)
