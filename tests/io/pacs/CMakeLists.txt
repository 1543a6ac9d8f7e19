# The PACS client against a real Orthanc each test starts (Debian's orthanc; tests/support/OrthancServer.h).
find_package(Qt6 6.4 REQUIRED COMPONENTS Network)
fivrs_add_test(test_pacs_client SOURCES test_pacs_client.cpp LIBS fivrs_io_pacs fivrs_io Qt6::Network)
# Orthanc's start and the retrievals time out against wall-clock limits: not beside render tests.
set_tests_properties(test_pacs_client PROPERTIES RUN_SERIAL TRUE)
# A segmentation sent back as DICOM SEG through fivrs-cli's store (in-process), listed by Orthanc
# and loaded again from the retrieved study.
fivrs_add_test(test_pacs_seg SOURCES test_pacs_seg.cpp ../dicomseg/SegFixture.cpp ../dicomseg/SegFixture.h
  LIBS fivrs_cli_light fivrs_io_pacs fivrs_io Qt6::Network)
set_tests_properties(test_pacs_seg PROPERTIES RUN_SERIAL TRUE)
