# Pupil Labs' Pupil Capture network API (ZeroMQ + msgpack, Debian: libzmq3-dev cppzmq-dev
# libmsgpack-cxx-dev; scripts/install-deps.sh installs them).
find_package(cppzmq QUIET CONFIG)
find_path(FIVRS_MSGPACK_INCLUDE_DIR msgpack.hpp)
if(NOT cppzmq_FOUND OR NOT FIVRS_MSGPACK_INCLUDE_DIR)
  message(FATAL_ERROR "The Pupil Labs eye-tracker plugin needs ZeroMQ (cppzmq) and msgpack-c++: "
                      "run scripts/install-deps.sh (Debian: libzmq3-dev cppzmq-dev libmsgpack-cxx-dev)")
endif()
find_package(Threads REQUIRED)

add_library(fivrs_eyetracker_pupil MODULE
  PupilPlugin.cpp pupil.json
  PupilTracker.cpp PupilTracker.h
  PupilRemote.cpp PupilRemote.h
  PupilDecoder.cpp PupilDecoder.h
  PupilCalibration.cpp PupilCalibration.h)
fivrs_module_headers(fivrs_eyetracker_pupil plugins/pupil)
target_include_directories(fivrs_eyetracker_pupil SYSTEM PRIVATE ${FIVRS_MSGPACK_INCLUDE_DIR})
# Header-only msgpack without Boost (its CMake package would require Boost).
target_compile_definitions(fivrs_eyetracker_pupil PRIVATE MSGPACK_NO_BOOST)
target_link_libraries(fivrs_eyetracker_pupil PRIVATE fivrs_eyetracking_interface cppzmq Threads::Threads)
set_target_properties(fivrs_eyetracker_pupil PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${FIVRS_PLUGIN_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Whatever links the loader gets the plugin built beside it (the session finds it at run time).
add_dependencies(fivrs_eyetracking fivrs_eyetracker_pupil)
