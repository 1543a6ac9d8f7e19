# Readers, writers and data sources. No VTK, no widgets.
add_library(fivrs_io STATIC
  DemoTemporalBone.cpp
  DataSource.cpp
  InfoJson.cpp
  Sha256.cpp)
target_link_libraries(fivrs_io PUBLIC fivrs_core PRIVATE nlohmann_json::nlohmann_json)
