# The DICOM reader against the real files in shared/data and synthetic series the test writes
# with DCMTK (the test links DCMTK itself for that).
find_package(DCMTK REQUIRED CONFIG)
fivrs_add_test(test_dicom
  SOURCES test_dicom.h test_dicom.cpp test_dicom_synthetic.cpp test_dicom_inputs.cpp
    test_dicom_frames.cpp
    DicomTestWriter.cpp DicomTestWriter.h SynthSeries.cpp SynthSeries.h
  LIBS fivrs_io_dicom DCMTK::DCMTK)
