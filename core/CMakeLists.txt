# The data and document model: plain C++ data plus Qt Core/Gui types and signals; no widgets, no VTK.
add_library(fivrs_core STATIC
  ImageGeometry.cpp Volume.cpp Segment.cpp Segmentation.cpp
  Document.cpp Document.h
  SegmentTableModel.cpp SegmentTableModel.h
  DatasetTableModel.cpp DatasetTableModel.h
  SliceImager.cpp
  SegmentationResampler.cpp SegmentationResampler.h)
target_include_directories(fivrs_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fivrs_core PUBLIC Qt6::Core Qt6::Gui)
