# Rendering library: the CPU packing and settings headless, the GL paths under Xvfb + llvmpipe.
fivrs_add_test(test_surface_field SOURCES test_surface_field.cpp LIBS fivrs_vtk)
fivrs_add_test(test_volume_render SOURCES test_volume_render.cpp LIBS fivrs_vtk GUI)
fivrs_add_test(test_shadow_map SOURCES test_shadow_map.cpp LIBS fivrs_vtk GUI)
fivrs_add_test(test_lightmap SOURCES test_lightmap.cpp LIBS fivrs_vtk GUI)
# fivrs-cli render, called in-process (the command's own source, the libraries the CLI links).
fivrs_add_test(test_render_command
  SOURCES test_render_command.cpp ${FIVRS_SOURCE_DIR}/app/cli/RenderCommand.cpp
  LIBS fivrs_vtk fivrs_io fivrs_io_replay GUI)
target_include_directories(test_render_command PRIVATE ${FIVRS_SOURCE_DIR}/app/cli)
# HMD output: headset profiles and the CPU lens model, the stereo eye views (headless), and the
# distortion pass on real frames (Xvfb + llvmpipe).
fivrs_add_test(test_headset_profile SOURCES test_headset_profile.cpp LIBS fivrs_vtk)
target_compile_definitions(test_headset_profile PRIVATE FIVRS_RESOURCE_DIR="${FIVRS_SOURCE_DIR}/resources")
fivrs_add_test(test_stereo_rig SOURCES test_stereo_rig.cpp LIBS fivrs_vtk)
fivrs_add_test(test_hmd_pass SOURCES test_hmd_pass.cpp LIBS fivrs_vtk GUI)
# The session's recording cameras: exact segment colours and depth in mm on a known scene.
fivrs_add_test(test_recording_cameras SOURCES test_recording_cameras.cpp LIBS fivrs_vtk GUI)

