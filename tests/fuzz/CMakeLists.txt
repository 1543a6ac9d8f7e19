# libFuzzer targets for the import parsers, only where the compiler provides libFuzzer (clang:
# `cmake --preset fuzz`, then scripts/fuzz.sh builds and runs them with corpora from shared/data).
# The sources under test are compiled into each target with the fuzzer's coverage and
# AddressSanitizer/UndefinedBehaviorSanitizer instrumentation; fivrs_core (data model) and the
# system libraries (zlib, libdeflate, yaml-cpp, libpng, DCMTK) are linked uninstrumented.
#   build-fuzz/tests/fuzz_segnrrd_metadata -max_len=16384 -rss_limit_mb=2048 CORPUS_DIR
#   build-fuzz/tests/fuzz_adf_yaml -max_len=16384 -rss_limit_mb=2048 CORPUS_DIR
#   build-fuzz/tests/fuzz_dicom_header -max_len=16384 -rss_limit_mb=2048 CORPUS_DIR
if(NOT CMAKE_CXX_COMPILER_ID MATCHES Clang)
  return()
endif()

set(fivrs_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
function(fivrs_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;MODULES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE ${fivrs_fuzz_flags})
  target_link_options(${name} PRIVATE ${fivrs_fuzz_flags})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  # The modules under test are compiled in, not linked: their include roots only.
  foreach(module IN LISTS F_MODULES)
    target_include_directories(${name} PRIVATE ${CMAKE_BINARY_DIR}/include/${module})
  endforeach()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endfunction()

find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
file(GLOB fivrs_fuzz_nrrd_sources CONFIGURE_DEPENDS ${FIVRS_SOURCE_DIR}/io/nrrd/*.cpp)
fivrs_add_fuzzer(fuzz_segnrrd_metadata
  SOURCES fuzz_segnrrd_metadata.cpp ${fivrs_fuzz_nrrd_sources} ${FIVRS_SOURCE_DIR}/io/common/MemoryGuard.cpp
  MODULES fivrs_io_nrrd fivrs_io_common
  LIBS fivrs_core ZLIB::ZLIB BZip2::BZip2 PkgConfig::LIBDEFLATE)

find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
fivrs_add_fuzzer(fuzz_adf_yaml
  SOURCES fuzz_adf_yaml.cpp ${FIVRS_SOURCE_DIR}/io/adf/AdfStorage.cpp ${FIVRS_SOURCE_DIR}/io/adf/ColorTable.cpp
          ${FIVRS_SOURCE_DIR}/io/adf/StackColors.cpp ${FIVRS_SOURCE_DIR}/io/adf/PngRgba.cpp ${FIVRS_SOURCE_DIR}/io/common/MemoryGuard.cpp
  MODULES fivrs_io_adf fivrs_io_common
  LIBS fivrs_core yaml-cpp nlohmann_json::nlohmann_json PNG::PNG)

find_package(DCMTK REQUIRED CONFIG)
find_package(Threads REQUIRED)
fivrs_add_fuzzer(fuzz_dicom_header
  SOURCES fuzz_dicom_header.cpp ${FIVRS_SOURCE_DIR}/io/dicom/DicomScanner.cpp ${FIVRS_SOURCE_DIR}/io/dicom/EnhancedMultiframe.cpp
          ${FIVRS_SOURCE_DIR}/io/dicom/DicomLibraries.cpp
  MODULES fivrs_io_dicom fivrs_io_common
  LIBS fivrs_core DCMTK::DCMTK Threads::Threads)
