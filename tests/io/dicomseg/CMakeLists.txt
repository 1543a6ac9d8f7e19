# DICOM SEG writer and reader on the real MR series of shared/data (the tests read the written
# file with DCMTK itself for the attribute checks, and damage copies of it), and SEG files
# through the normal loader.
find_package(DCMTK REQUIRED CONFIG)
fivrs_add_test(test_dicomseg SOURCES test_dicomseg.cpp SegFixture.cpp SegFixture.h
  LIBS fivrs_io_dicomseg fivrs_io DCMTK::DCMTK)
fivrs_add_test(test_dicomseg_loading SOURCES test_dicomseg_loading.cpp SegFixture.cpp SegFixture.h
  LIBS fivrs_io_dicomseg fivrs_io DCMTK::DCMTK nlohmann_json::nlohmann_json)
