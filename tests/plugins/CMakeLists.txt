# Eye-tracker plugins (plugins/): the loader, the Pupil Labs client against a stand-in Pupil
# Capture (pupil_standin.py: python3-zmq + python3-msgpack from Debian), its message decoder.
set(FIVRS_PUPIL_STANDIN ${CMAKE_CURRENT_SOURCE_DIR}/pupil_standin.py)

# A plugin that cannot be loaded, outside the application's plugin folder (the loader's errors).
add_library(fivrs_test_broken_eyetracker MODULE broken/BrokenPlugin.cpp broken/broken.json)
target_link_libraries(fivrs_test_broken_eyetracker PRIVATE fivrs_eyetracking_interface)
set_target_properties(fivrs_test_broken_eyetracker PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugin-fixtures)

fivrs_add_test(test_eyetracker_loader SOURCES test_eyetracker_loader.cpp LIBS fivrs_eyetracking)
add_dependencies(test_eyetracker_loader fivrs_eyetracker_pupil fivrs_test_broken_eyetracker)
target_compile_definitions(test_eyetracker_loader PRIVATE
  FIVRS_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins"
  FIVRS_BROKEN_PLUGIN="$<TARGET_FILE:fivrs_test_broken_eyetracker>")

fivrs_add_test(test_pupil_tracker SOURCES test_pupil_tracker.cpp PupilStandIn.h LIBS fivrs_eyetracking)
add_dependencies(test_pupil_tracker fivrs_eyetracker_pupil)
target_compile_definitions(test_pupil_tracker PRIVATE FIVRS_PUPIL_STANDIN="${FIVRS_PUPIL_STANDIN}")
set_tests_properties(test_pupil_tracker PROPERTIES TIMEOUT 120)
fivrs_add_test(test_pupil_calibration SOURCES test_pupil_calibration.cpp PupilStandIn.h LIBS fivrs_eyetracking)
add_dependencies(test_pupil_calibration fivrs_eyetracker_pupil)
target_compile_definitions(test_pupil_calibration PRIVATE FIVRS_PUPIL_STANDIN="${FIVRS_PUPIL_STANDIN}")
set_tests_properties(test_pupil_calibration PROPERTIES TIMEOUT 120)

# The decoder is compiled in (it lives inside the plugin module).
find_path(FIVRS_MSGPACK_INCLUDE_DIR msgpack.hpp)
fivrs_add_test(test_pupil_decoder
  SOURCES test_pupil_decoder.cpp ${FIVRS_SOURCE_DIR}/plugins/pupil/PupilDecoder.cpp
  LIBS fivrs_eyetracking_interface)
target_include_directories(test_pupil_decoder SYSTEM PRIVATE ${FIVRS_MSGPACK_INCLUDE_DIR})
target_include_directories(test_pupil_decoder PRIVATE ${CMAKE_BINARY_DIR}/include/fivrs_eyetracker_pupil)
target_compile_definitions(test_pupil_decoder PRIVATE MSGPACK_NO_BOOST)
