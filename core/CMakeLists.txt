# The data: volumes, geometry, segmentations, segments, slice imaging. Plain C++ (no Qt, no VTK):
# everything else builds on it, the simulation thread included.
add_library(fivrs_core STATIC
  ImageGeometry.cpp Volume.cpp Segment.cpp Segmentation.cpp
  TissueNameRules.cpp TissueNameRules.h FivrsAnatomyTable.cpp FivrsAnatomyTable.h
  SliceImager.cpp
  SegmentationResampler.cpp SegmentationResampler.h
  DrilledAnatomy.cpp DrilledAnatomy.h
  RemovedVolume.cpp RemovedVolume.h)
fivrs_module_headers(fivrs_core core)
