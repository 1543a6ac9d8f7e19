# DICOM networking (C-ECHO, C-FIND, C-GET, C-MOVE, C-STORE and our storage SCP) through DCMTK's
# dcmnet: the protocol is DCMTK's, the choice of services, keys and folders is ours.
find_package(Threads REQUIRED)
add_library(fivrs_io_pacs STATIC
  PacsTypes.cpp PacsTypes.h
  PacsClient.cpp PacsClient.h
  StorageScp.cpp StorageScp.h
  IncomingFolder.cpp IncomingFolder.h
  DicomNetwork.cpp DicomNetwork.h)
target_link_libraries(fivrs_io_pacs PUBLIC fivrs_core PRIVATE fivrs_io_dicom DCMTK::DCMTK Threads::Threads)
fivrs_module_headers(fivrs_io_pacs io/pacs)
