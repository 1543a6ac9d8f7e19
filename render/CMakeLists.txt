# What to render and the math behind it, without VTK: the look (RenderSettings, CT presets), the
# segment surface fields the ray caster samples, headset profiles and the lens model, the
# operating-room lightmap's spherical harmonics. vtk_ext/ turns these into VTK objects.
add_library(fivrs_render STATIC
  RenderSettings.cpp RenderSettings.h
  CtPresets.cpp CtPresets.h
  SurfaceFieldBuilder.cpp SurfaceFieldBuilder.h
  HeadsetProfile.cpp HeadsetProfile.h
  LensDistortion.cpp LensDistortion.h
  Lightmap.cpp Lightmap.h
  CriticalDistanceRamp.cpp CriticalDistanceRamp.h)
fivrs_module_headers(fivrs_render render)
target_link_libraries(fivrs_render PUBLIC fivrs_core PRIVATE nlohmann_json::nlohmann_json)
