# devices/: input devices and the mixer's safety rules, all headless (no USB needed).
fivrs_add_test(test_devices_mixer SOURCES test_devices_mixer.cpp FakeDevices.h LIBS fivrs_devices)
fivrs_add_test(test_devices_joystick SOURCES test_devices_joystick.cpp LIBS fivrs_devices)
fivrs_add_test(test_devices_hid SOURCES test_devices_hid.cpp LIBS fivrs_devices)
fivrs_add_test(test_devices_keyboard SOURCES test_devices_keyboard.cpp LIBS fivrs_devices)
fivrs_add_test(test_devices_monitor SOURCES test_devices_monitor.cpp LIBS fivrs_devices)
fivrs_add_test(test_devices_model SOURCES test_devices_model.cpp FakeDevices.h LIBS fivrs_devices)

# Stand-ins for the haptic vendors' libraries (OpenHaptics libHD.so, Force Dimension libdhd.so),
# built here so the back-ends are tested without an SDK or a device; the test links them for their
# controls and the back-ends dlopen the same files.
find_package(Threads REQUIRED)
foreach(vendor hd dhd)
  if(vendor STREQUAL "hd")
    set(source standin/StandInHd.cpp)
    set(output HD)
  else()
    set(source standin/StandInDhd.cpp)
    set(output dhd)
  endif()
  add_library(fivrs_standin_${vendor} SHARED ${source} standin/StandInDevice.h standin/StandInControl.h)
  set_target_properties(fivrs_standin_${vendor} PROPERTIES OUTPUT_NAME ${output}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/standin)
  target_link_libraries(fivrs_standin_${vendor} PRIVATE Threads::Threads)
endforeach()
fivrs_add_test(test_devices_haptic_backends SOURCES test_devices_haptic_backends.cpp StandIns.h
  LIBS fivrs_devices fivrs_standin_hd fivrs_standin_dhd)
target_compile_definitions(test_devices_haptic_backends PRIVATE
  FIVRS_STANDIN_HD="$<TARGET_FILE:fivrs_standin_hd>" FIVRS_STANDIN_DHD="$<TARGET_FILE:fivrs_standin_dhd>")
fivrs_add_test(test_devices_haptic_workspace SOURCES test_devices_haptic_workspace.cpp LIBS fivrs_devices)
