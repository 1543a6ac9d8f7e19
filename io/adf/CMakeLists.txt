# FIVRS / AMBF ADF volumes: YAML + RGBA PNG stacks, read and written.
find_package(yaml-cpp REQUIRED)
add_library(fivrs_io_adf STATIC AdfStorage.cpp ColorTable.cpp)
target_link_libraries(fivrs_io_adf PUBLIC fivrs_core PRIVATE fivrs_io_common yaml-cpp nlohmann_json::nlohmann_json)
