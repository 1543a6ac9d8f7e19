fivrs_add_test(test_main_window SOURCES test_main_window.cpp LIBS fivrs_app GUI)
fivrs_add_test(test_dicom_browser SOURCES test_dicom_browser.cpp LIBS fivrs_app GUI)
fivrs_add_test(test_drill_sound_player SOURCES test_drill_sound_player.cpp LIBS fivrs_app)
fivrs_add_test(test_drill_session SOURCES test_drill_session.cpp LIBS fivrs_app GUI)
