# Readers, writers and data sources. No VTK, no widgets. Each format family is its own library.
add_subdirectory(nrrd)
add_subdirectory(dicom)

add_library(fivrs_io STATIC
  DemoTemporalBone.cpp
  DataSource.cpp
  InfoJson.cpp
  Sha256.cpp)
target_link_libraries(fivrs_io PUBLIC fivrs_core fivrs_io_nrrd fivrs_io_dicom PRIVATE nlohmann_json::nlohmann_json)
