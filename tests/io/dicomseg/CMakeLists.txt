# DICOM SEG writer and reader on the real MR series of shared/data (the test reads the written
# file with DCMTK itself for the attribute checks, and damages copies of it).
find_package(DCMTK REQUIRED CONFIG)
fivrs_add_test(test_dicomseg SOURCES test_dicomseg.cpp LIBS fivrs_io_dicomseg fivrs_io DCMTK::DCMTK)
