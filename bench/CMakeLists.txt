# fivrs-bench: speed and memory figures (never asserted in tests).
add_executable(fivrs-bench main.cpp Benchmark.h bench_startup.cpp bench_slice.cpp)
target_link_libraries(fivrs-bench PRIVATE fivrs_io fivrs_widgets)
