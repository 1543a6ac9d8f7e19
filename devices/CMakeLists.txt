# Input devices for drilling: keyboard, SpaceMouse, foot pedals, haptic devices, hot-plug, and the
# mixer that turns them into sim::DrillInput (sim/streams). Qt Core/Gui only: no widgets, no VTK.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
# Haptic devices: the vendors' libraries (OpenHaptics libHD.so, Force Dimension libdhd.so) are
# dlopen()ed at run time, so no SDK is needed to build.
# hidraw reads next to the kernel's drivers (a keyboard-style pedal keeps working as a keyboard);
# the libusb backend would detach them. Either works with the code.
pkg_check_modules(HIDAPI IMPORTED_TARGET hidapi-hidraw)
if(NOT HIDAPI_FOUND)
  pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-libusb)
endif()
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)

add_library(fivrs_devices STATIC
  DeviceTypes.h PoseMath.h
  InputDevice.cpp InputDevice.h
  GoalTracker.cpp GoalTracker.h
  InputMixer.cpp InputMixer.h
  KeyboardMouseDevice.cpp KeyboardMouseDevice.h
  JoystickIds.cpp JoystickIds.h
  JoystickPedal.cpp JoystickPedal.h
  PedalSettings.cpp PedalSettings.h
  PedalCalibrator.cpp PedalCalibrator.h
  HidReports.cpp HidReports.h
  HidDeviceIds.cpp HidDeviceIds.h
  HidInputDevice.cpp HidInputDevice.h
  HidFootPedal.cpp HidFootPedal.h
  SpaceMouse.cpp SpaceMouse.h
  HapticWorkspace.cpp HapticWorkspace.h
  HapticWorkspaceSettings.cpp HapticWorkspaceSettings.h
  HapticDevice.cpp HapticDevice.h
  SimulatedHapticDevice.cpp SimulatedHapticDevice.h
  VendorLibrary.cpp VendorLibrary.h
  HapticServoDevice.cpp HapticServoDevice.h
  OpenHapticsApi.cpp OpenHapticsApi.h
  OpenHapticsDevice.cpp OpenHapticsDevice.h
  ForceDimensionApi.cpp ForceDimensionApi.h
  ForceDimensionDevice.cpp ForceDimensionDevice.h
  UsbHotplug.cpp UsbHotplug.h
  DeviceMonitor.cpp DeviceMonitor.h
  DevicesModel.cpp DevicesModel.h)
fivrs_module_headers(fivrs_devices devices)
target_link_libraries(fivrs_devices
  PUBLIC fivrs_sim_streams Qt6::Core Qt6::Gui
  PRIVATE PkgConfig::HIDAPI PkgConfig::LIBUSB Threads::Threads ${CMAKE_DL_LIBS})
