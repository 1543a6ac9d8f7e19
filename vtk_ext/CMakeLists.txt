# VTK subclasses and rendering helpers: read the model, never reach up into widgets.

# The GLSL lives in resources/shaders/ and is embedded at build time (a header of raw strings),
# regenerated whenever a .glsl file changes.
set(FIVRS_SHADER_SOURCES
  ${FIVRS_SOURCE_DIR}/resources/shaders/volume_dec.glsl
  ${FIVRS_SOURCE_DIR}/resources/shaders/volume_march.glsl
  ${FIVRS_SOURCE_DIR}/resources/shaders/volume_init.glsl
  ${FIVRS_SOURCE_DIR}/resources/shaders/volume_impl.glsl
  ${FIVRS_SOURCE_DIR}/resources/shaders/hmd_distortion.glsl)
set(FIVRS_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/vtk_ext/ShaderSources.h)
add_custom_command(
  OUTPUT ${FIVRS_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${FIVRS_SHADER_HEADER} "-DSOURCES=${FIVRS_SHADER_SOURCES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedShaders.cmake
  DEPENDS ${FIVRS_SHADER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedShaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

find_package(OpenGL REQUIRED)
find_package(Threads REQUIRED)
find_package(X11 REQUIRED)  # OffscreenRenderer probes the display before VTK would abort on none

add_library(fivrs_vtk STATIC
  PartialTextureUploader.cpp
  IsoSurfaceShader.cpp
  VolumeScene.cpp
  OffscreenRenderer.cpp
  RecordingCameras.cpp
  DrillActor.cpp
  StereoRig.cpp
  HmdDistortionPass.cpp
  ShadowMapPass.cpp
  ${FIVRS_SHADER_HEADER})
target_include_directories(fivrs_vtk PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
fivrs_module_headers(fivrs_vtk vtk_ext)
target_link_libraries(fivrs_vtk PUBLIC fivrs_core fivrs_render ${VTK_LIBRARIES}
  PRIVATE OpenGL::GL X11::X11 Threads::Threads nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS fivrs_vtk MODULES ${VTK_LIBRARIES})
