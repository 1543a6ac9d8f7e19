# Session recording and reading (HDF5, INTERFACES.md "Recording"). Qt Core only; no widgets, no VTK.
# It writes the simulation's streams (sim/streams), never the physics.
if(NOT HDF5_FOUND)
  find_package(HDF5 REQUIRED COMPONENTS C CXX)
endif()

add_library(fivrs_io_recording STATIC
  RecordingSchema.h StorageLayout.h Recording.h
  RecordingMetadata.cpp RecordingMetadata.h
  Hdf5Util.cpp Hdf5Util.h
  Hdf5Column.cpp Hdf5Column.h
  GroupWriters.cpp GroupWriters.h
  CriticalDistanceWriter.cpp CriticalDistanceWriter.h TemperatureWriter.cpp TemperatureWriter.h
  GazeWriter.cpp GazeWriter.h
  VisionWriter.cpp VisionWriter.h CameraCompression.h ChunkCompressor.cpp ChunkCompressor.h ChunkCodecs.cpp ChunkCodecs.h Lz4Filter.cpp Lz4Filter.h
  CameraQueue.h
  MetadataIo.cpp MetadataIo.h
  MetadataV3.cpp MetadataV3.h RecordingCamera.h
  RecordingFile.cpp RecordingFile.h
  EventText.cpp EventText.h
  SessionNaming.cpp SessionNaming.h
  SessionRecorder.cpp SessionRecorder.h
  RecordingFileReader.cpp RecordingFileReader.h
  SessionReader.cpp SessionReader.h)
fivrs_module_headers(fivrs_io_recording io/recording)
target_compile_definitions(fivrs_io_recording PRIVATE FIVRS_VERSION="${PROJECT_VERSION}")
# HDF5's headers are included by the public headers (H5Cpp.h in Hdf5Column.h...): PUBLIC.
if(TARGET HDF5::HDF5)
  target_link_libraries(fivrs_io_recording PUBLIC HDF5::HDF5)
else()
  target_include_directories(fivrs_io_recording SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(fivrs_io_recording PUBLIC ${HDF5_DEFINITIONS})
  target_link_libraries(fivrs_io_recording PUBLIC ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
endif()
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
target_link_libraries(fivrs_io_recording PUBLIC fivrs_sim_streams fivrs_core Qt6::Core Threads::Threads)
target_link_libraries(fivrs_io_recording PRIVATE PkgConfig::LIBDEFLATE PkgConfig::LZ4)

