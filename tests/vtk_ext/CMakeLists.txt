# Rendering library: the CPU packing and settings headless, the GL paths under Xvfb + llvmpipe.
fivrs_add_test(test_volume_render SOURCES test_volume_render.cpp LIBS fivrs_vtk GUI)
fivrs_add_test(test_shadow_map SOURCES test_shadow_map.cpp LIBS fivrs_vtk GUI)
fivrs_add_test(test_lightmap SOURCES test_lightmap.cpp LIBS fivrs_vtk GUI)
# fivrs-cli render, called in-process (the CLI's command library).
fivrs_add_test(test_render_command SOURCES test_render_command.cpp LIBS fivrs_cli_commands GUI)
# HMD output: the stereo eye views (headless) and the
# distortion pass on real frames (Xvfb + llvmpipe).
fivrs_add_test(test_stereo_rig SOURCES test_stereo_rig.cpp LIBS fivrs_vtk)
fivrs_add_test(test_hmd_pass SOURCES test_hmd_pass.cpp LIBS fivrs_vtk GUI)
# The session's recording cameras: exact segment colours and depth in mm on a known scene.
fivrs_add_test(test_recording_cameras SOURCES test_recording_cameras.cpp LIBS fivrs_vtk GUI)

