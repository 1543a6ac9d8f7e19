# NRRD / NHDR / 3D Slicer seg.nrrd storage.
add_library(fivrs_io_nrrd STATIC NrrdPlaceholder.cpp)
target_link_libraries(fivrs_io_nrrd PUBLIC fivrs_core)
