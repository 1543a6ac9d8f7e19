# FIVRS / AMBF ADF volumes: YAML + RGBA PNG stacks, read and written (PNG through libpng).
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
add_library(fivrs_io_adf STATIC AdfStorage.cpp ColorTable.cpp StackColors.cpp StackColors.h PngRgba.cpp PngRgba.h)
target_link_libraries(fivrs_io_adf PUBLIC fivrs_core fivrs_io_common PRIVATE yaml-cpp nlohmann_json::nlohmann_json PNG::PNG)
fivrs_module_headers(fivrs_io_adf io/adf)
