include(view3d.cmake OPTIONAL)
fivrs_add_test(test_slice_view SOURCES test_slice_view.cpp LIBS fivrs_widgets GUI)
# The 3D view's HMD output on the demo anatomy (loads demo:temporal-bone through io/).
fivrs_add_test(test_view3d_hmd SOURCES test_view3d_hmd.cpp LIBS fivrs_widgets fivrs_io GUI)
fivrs_add_test(test_segments_panel SOURCES test_segments_panel.cpp LIBS fivrs_widgets GUI)
fivrs_add_test(test_haptic_workspace_box SOURCES test_haptic_workspace_box.cpp LIBS fivrs_widgets)
fivrs_add_test(test_pedal_box SOURCES test_pedal_box.cpp LIBS fivrs_widgets GUI)
