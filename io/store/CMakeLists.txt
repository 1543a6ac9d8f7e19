# The local DICOM store's index (SQLite through Qt SQL; Debian's libqt6sql6-sqlite driver).
find_package(Qt6 6.4 REQUIRED COMPONENTS Sql)
add_library(fivrs_io_store STATIC LocalDicomStore.cpp LocalDicomStore.h)
target_link_libraries(fivrs_io_store PUBLIC Qt6::Core PRIVATE Qt6::Sql fivrs_io_dicom)
fivrs_module_headers(fivrs_io_store io/store)
