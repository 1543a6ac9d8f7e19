# fivrs-cli batch: the jobs file, the local executor and a real one-node Slurm (skipped where
# Slurm is not installed), running the real fivrs-cli.
find_package(Qt6 6.4 REQUIRED COMPONENTS Network)
fivrs_add_test(test_batch SOURCES test_batch.cpp LIBS fivrs_cli_light fivrs_batch fivrs_io fivrs_sim_streams Qt6::Network nlohmann_json::nlohmann_json)
target_compile_definitions(test_batch PRIVATE FIVRS_CLI="$<TARGET_FILE:fivrs-cli>")
add_dependencies(test_batch fivrs-cli)
set_tests_properties(test_batch PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
