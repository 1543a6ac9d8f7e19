# Readers, writers and data sources. No VTK, no widgets, no Qt Gui. Each format family is its own
# library (a folder below io/); this folder's own library is the front over them: data sources
# (files, folders, demo:) and the writers, both through one registry of formats (FileFormats.h),
# the info JSON, the demo anatomy.
add_subdirectory(common)
add_subdirectory(nrrd)
add_subdirectory(adf)
add_subdirectory(nifti)
add_subdirectory(dicom)
add_subdirectory(dicomseg)
add_subdirectory(recording)
add_subdirectory(pacs)
add_subdirectory(store)

# SHA-256 of the voxels (info's data_sha256) through libcrypto: Qt's is 10x slower.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(fivrs_io STATIC
  DemoTemporalBone.cpp
  demo/TemporalBoneAnatomy.cpp
  FileFormats.cpp FileFormats.h
  DataSource.cpp
  InfoJson.cpp
  Sha256.cpp
  DatasetWriter.cpp
  DicomSegLoading.cpp DicomSegLoading.h
  DicomSegExport.cpp DicomSegExport.h)
fivrs_module_headers(fivrs_io io SUBFOLDERS demo)
target_link_libraries(fivrs_io PUBLIC fivrs_core fivrs_io_common fivrs_io_nrrd fivrs_io_dicom fivrs_io_dicomseg fivrs_io_adf fivrs_io_nifti
  PRIVATE Qt6::Core nlohmann_json::nlohmann_json OpenSSL::Crypto)

# Replaying a recording onto its anatomy needs the readers of every format (fivrs_io).
add_subdirectory(replay)
