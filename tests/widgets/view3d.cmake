fivrs_add_test(test_view3d SOURCES test_view3d.cpp LIBS fivrs_widgets GUI)
