# Rendering library: the CPU packing and settings headless, the GL paths under Xvfb + llvmpipe.
fivrs_add_test(test_surface_field SOURCES test_surface_field.cpp LIBS fivrs_vtk)
fivrs_add_test(test_volume_render SOURCES test_volume_render.cpp LIBS fivrs_vtk GUI)
# fivrs-cli render, called in-process (the command's own source, the libraries the CLI links).
fivrs_add_test(test_render_command
  SOURCES test_render_command.cpp ${FIVRS_SOURCE_DIR}/app/cli/RenderCommand.cpp
  LIBS fivrs_vtk fivrs_io fivrs_io_replay GUI)
target_include_directories(test_render_command PRIVATE ${FIVRS_SOURCE_DIR}/app/cli)
