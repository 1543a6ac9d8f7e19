# Readers, writers and data sources. No VTK, no widgets. Each format family is its own library.
# Shared by the readers: memory checks before allocating, what a file ending means.
add_library(fivrs_io_common STATIC MemoryGuard.cpp FileEnding.cpp)
target_link_libraries(fivrs_io_common PUBLIC fivrs_core)

add_subdirectory(nrrd)
add_subdirectory(adf)
add_subdirectory(nifti)
add_subdirectory(dicom)
add_subdirectory(recording)

add_library(fivrs_io STATIC
  DemoTemporalBone.cpp
  demo/TemporalBoneAnatomy.cpp
  DataSource.cpp
  InfoJson.cpp
  Sha256.cpp
  DatasetWriter.cpp)
target_link_libraries(fivrs_io PUBLIC fivrs_core fivrs_io_common fivrs_io_nrrd fivrs_io_dicom fivrs_io_adf fivrs_io_nifti PRIVATE nlohmann_json::nlohmann_json)
