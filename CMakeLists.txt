cmake_minimum_required(VERSION 3.25)
# C is needed by FindHDF5 (also used inside ITK's config).
project(fivrs VERSION 0.1.0 DESCRIPTION "FIVRS Workstation for skull-base surgery" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

option(FIVRS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FIVRS_SANITIZE_THREAD "Build with ThreadSanitizer (the tsan preset: threaded modules and their tests)" OFF)
option(FIVRS_BUILD_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(FIVRS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FIVRS_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)
# VTK's config must get an explicit component list: without one it looks for Qt 5 (STACK.md).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2 RenderingAnnotation
  RenderingFreeType InteractionStyle InteractionWidgets FiltersSources ImagingCore IOImage)
find_package(nlohmann_json 3 REQUIRED)
# Only versions are needed from these until the import issue links them (Help > About).
find_package(ITK 5.2 QUIET COMPONENTS ITKCommon)
find_package(DCMTK QUIET CONFIG)
find_package(HDF5 QUIET COMPONENTS C CXX)

set(FIVRS_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# ../shared/data beside the project: tests and benchmarks read the real files from there.
get_filename_component(FIVRS_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" ABSOLUTE)

include(cmake/FivrsModule.cmake)
# Lowest layer first (ARCHITECTURE.md has the dependency table; CI checks it).
add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(editor)
add_subdirectory(autoseg)
add_subdirectory(render)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(batch)
add_subdirectory(devices)
add_subdirectory(plugins)
add_subdirectory(vtk_ext)
add_subdirectory(widgets)
add_subdirectory(app)
# The sanitizer presets skip the benchmarks (no test runs them; they cost a minute of CI).
option(FIVRS_BUILD_BENCH "Build fivrs-bench" ON)
if(FIVRS_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(FIVRS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
