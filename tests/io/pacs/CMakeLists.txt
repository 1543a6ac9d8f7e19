# The PACS client against a real Orthanc each test starts (Debian's orthanc; tests/support/OrthancServer.h).
find_package(Qt6 6.4 REQUIRED COMPONENTS Network)
fivrs_add_test(test_pacs_client SOURCES test_pacs_client.cpp LIBS fivrs_io_pacs fivrs_io Qt6::Network)
# Orthanc's start and the retrievals time out against wall-clock limits: not beside render tests.
set_tests_properties(test_pacs_client PROPERTIES RUN_SERIAL TRUE)
