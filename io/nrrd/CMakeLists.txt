# NRRD / NHDR / 3D Slicer seg.nrrd storage.
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
# libdeflate inflates whole gzip payloads 2-3x faster than zlib (NrrdDataReader's fast path).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
add_library(fivrs_io_nrrd STATIC
  NrrdText.cpp NrrdText.h
  NrrdHeader.cpp NrrdHeader.h
  NrrdLayout.cpp NrrdLayout.h
  NrrdCompression.cpp NrrdCompression.h
  NrrdDataReader.cpp NrrdDataReader.h NrrdPayloadIo.h NrrdTextDecoder.cpp
  SegNrrdStorage.cpp SegNrrdStorage.h
  NrrdReader.cpp NrrdReader.h
  NrrdWriter.cpp NrrdWriter.h)
target_link_libraries(fivrs_io_nrrd PUBLIC fivrs_core fivrs_io_common PRIVATE ZLIB::ZLIB BZip2::BZip2 PkgConfig::LIBDEFLATE)
fivrs_module_headers(fivrs_io_nrrd io/nrrd)
