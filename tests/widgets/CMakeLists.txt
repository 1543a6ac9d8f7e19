include(view3d.cmake OPTIONAL)
fivrs_add_test(test_slice_view SOURCES test_slice_view.cpp LIBS fivrs_widgets GUI)
