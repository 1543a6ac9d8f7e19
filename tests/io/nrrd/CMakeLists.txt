# NRRD / NHDR / seg.nrrd reader and writer tests (real files from shared/data + synthetic fixtures).
find_package(ZLIB REQUIRED)
fivrs_add_test(test_nrrd
  SOURCES NrrdTest.h test_nrrd_main.cpp test_nrrd_real.cpp test_nrrd_synthetic.cpp test_nrrd_errors.cpp
          test_nrrd_roundtrip.cpp test_nrrd_gzip.cpp test_nrrd_materials.cpp
  LIBS fivrs_io_nrrd ZLIB::ZLIB)

# libFuzzer target for the header parser and reader, only where the compiler provides libFuzzer.
# The NRRD sources are compiled into it so that libFuzzer sees their coverage.
#   build/tests/fuzz_nrrd_header -max_len=8192 -rss_limit_mb=2048 CORPUS_DIR
if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  find_package(BZip2 REQUIRED)
  file(GLOB fivrs_nrrd_sources CONFIGURE_DEPENDS ${FIVRS_SOURCE_DIR}/io/nrrd/*.cpp)
  add_executable(fuzz_nrrd_header fuzz_nrrd_header.cpp ${fivrs_nrrd_sources} ${FIVRS_SOURCE_DIR}/io/common/MemoryGuard.cpp)
  target_include_directories(fuzz_nrrd_header PRIVATE
    ${CMAKE_BINARY_DIR}/include/fivrs_io_nrrd ${CMAKE_BINARY_DIR}/include/fivrs_io_common)
  target_compile_options(fuzz_nrrd_header PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_nrrd_header PRIVATE -fsanitize=fuzzer,address,undefined)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
  target_link_libraries(fuzz_nrrd_header PRIVATE fivrs_core ZLIB::ZLIB BZip2::BZip2 PkgConfig::LIBDEFLATE)
  set_target_properties(fuzz_nrrd_header PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endif()
