# What to render, without VTK: the CPU surface-field packing, settings and presets, headset
# profiles and the CPU lens model (all headless).
fivrs_add_test(test_surface_field SOURCES test_surface_field.cpp LIBS fivrs_render)
fivrs_add_test(test_headset_profile SOURCES test_headset_profile.cpp LIBS fivrs_render)
target_compile_definitions(test_headset_profile PRIVATE FIVRS_RESOURCE_DIR="${FIVRS_SOURCE_DIR}/resources")
