# VTK subclasses and rendering helpers: read the model, never reach up into widgets.
add_library(fivrs_vtk STATIC
  LabelVolumeRenderer.cpp)
target_link_libraries(fivrs_vtk PUBLIC fivrs_core ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS fivrs_vtk MODULES ${VTK_LIBRARIES})
