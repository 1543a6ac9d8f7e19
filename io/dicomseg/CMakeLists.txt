# DICOM Segmentation objects (DCMTK's dcmseg, dcmiod, dcmfg): a segmentation written as a SEG of
# the series it was made on, and SEG files read back as segmentations. The series' grid and
# slice-to-image mapping come from io/dicom's scanner and slice geometry.
find_package(DCMTK REQUIRED CONFIG)
add_library(fivrs_io_dicomseg STATIC
  SourceSeries.cpp SourceSeries.h
  SegTerminology.cpp SegTerminology.h
  DicomSegWriter.cpp DicomSegWriter.h
  SegFrameTable.cpp SegFrameTable.h
  DicomSegReader.cpp DicomSegReader.h)
target_link_libraries(fivrs_io_dicomseg PUBLIC fivrs_core PRIVATE fivrs_io_dicom DCMTK::DCMTK)
fivrs_module_headers(fivrs_io_dicomseg io/dicomseg)
