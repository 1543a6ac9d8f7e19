# The data and document model: plain C++ data plus Qt Core signals; no widgets, no VTK.
add_library(fivrs_core STATIC
  ImageGeometry.cpp Volume.cpp Segment.cpp Segmentation.cpp)
target_include_directories(fivrs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fivrs_core PUBLIC Qt6::Core)
