# devices/: input devices and the mixer's safety rules, all headless (no USB needed).
fivrs_add_test(test_devices_mixer SOURCES test_devices_mixer.cpp FakeDevices.h LIBS fivrs_devices)
fivrs_add_test(test_devices_joystick SOURCES test_devices_joystick.cpp LIBS fivrs_devices)
fivrs_add_test(test_devices_hid SOURCES test_devices_hid.cpp LIBS fivrs_devices)
fivrs_add_test(test_devices_keyboard SOURCES test_devices_keyboard.cpp LIBS fivrs_devices)
fivrs_add_test(test_devices_monitor SOURCES test_devices_monitor.cpp LIBS fivrs_devices)
fivrs_add_test(test_devices_model SOURCES test_devices_model.cpp FakeDevices.h LIBS fivrs_devices)
