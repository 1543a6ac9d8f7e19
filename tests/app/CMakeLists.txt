fivrs_add_test(test_main_window SOURCES test_main_window.cpp LIBS fivrs_app GUI)
