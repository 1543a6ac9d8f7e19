# Qt widgets: the VTK bridge, the views and the dock panels (thin views on core models).
add_library(fivrs_widgets STATIC
  VtkBridgeWidget.cpp
  View3DWidget.cpp
  View3DHmd.cpp
  SliceView.cpp
  SegmentsPanel.cpp
  DataPanel.cpp
  WindowLevelBar.cpp
  RenderingPanel.cpp
  DevicesPanel.cpp DevicesPanel.h
  HapticWorkspaceBox.cpp HapticWorkspaceBox.h
  PedalBox.cpp PedalBox.h
  FrameMirror.cpp FrameMirror.h
  Bind.h)
fivrs_module_headers(fivrs_widgets widgets)
target_link_libraries(fivrs_widgets PUBLIC fivrs_core fivrs_model fivrs_render fivrs_vtk fivrs_devices Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
vtk_module_autoinit(TARGETS fivrs_widgets MODULES ${VTK_LIBRARIES})
