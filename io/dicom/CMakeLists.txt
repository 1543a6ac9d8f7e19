# DICOM series import through DCMTK (JPEG 2000 through GDCM).
add_library(fivrs_io_dicom STATIC DicomPlaceholder.cpp)
target_link_libraries(fivrs_io_dicom PUBLIC fivrs_core)
