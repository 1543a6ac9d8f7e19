# fivrs-bench: speed and memory figures (never asserted in tests).
add_executable(fivrs-bench main.cpp Benchmark.h bench_startup.cpp bench_slice.cpp bench_render.cpp bench_shadows.cpp RenderBench.h
  bench_import.cpp bench_drill.cpp bench_record.cpp RecordBench.h RecordCapture.cpp RecordCamera.cpp
  bench_hmd.cpp bench_cameras.cpp bench_pose.cpp bench_cli.cpp bench_mirror.cpp bench_thermal.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(fivrs-bench PRIVATE fivrs_io fivrs_io_recording fivrs_sim fivrs_engine fivrs_sim_metrics fivrs_model fivrs_widgets ZLIB::ZLIB)
# The drilling benchmarks build their bone block with the drilling tests' fixture.
target_include_directories(fivrs-bench PRIVATE ${FIVRS_SOURCE_DIR}/tests)
