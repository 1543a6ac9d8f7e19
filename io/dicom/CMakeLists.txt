# DICOM series import through DCMTK; JPEG 2000 (which DCMTK 3.6.7 cannot decode) through
# OpenJPEG directly, not GDCM's codec wrapper (see Jpeg2000Decoder.h).
find_package(DCMTK REQUIRED CONFIG)
# Debian's libopenjp2-7-dev exports targets for tools and libopenjpip it does not ship; its
# config then prints a "references the file ... does not exist" status block for each. Only the
# openjp2 library is used here, so hide those lines.
set(_fivrs_log_level "${CMAKE_MESSAGE_LOG_LEVEL}")
set(CMAKE_MESSAGE_LOG_LEVEL WARNING)
find_package(OpenJPEG REQUIRED CONFIG)
set(CMAKE_MESSAGE_LOG_LEVEL "${_fivrs_log_level}")
find_package(Threads REQUIRED)
add_library(fivrs_io_dicom STATIC
  DicomReader.cpp DicomReader.h
  DicomScanner.cpp DicomScanner.h
  DicomLibraries.cpp DicomLibraries.h
  EnhancedMultiframe.cpp EnhancedMultiframe.h
  SeriesGrouper.cpp SeriesGrouper.h
  SliceGeometry.cpp SliceGeometry.h
  PixelDecoder.cpp PixelDecoder.h
  Jpeg2000Decoder.cpp Jpeg2000Decoder.h
  PixelConvert.h DcmtkAccess.h DicomTypes.h Parallel.h)
target_link_libraries(fivrs_io_dicom PUBLIC fivrs_core fivrs_io_common PRIVATE DCMTK::DCMTK openjp2 Threads::Threads)
fivrs_module_headers(fivrs_io_dicom io/dicom)
