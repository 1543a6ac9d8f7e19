# Batch execution of fivrs-cli jobs (fivrs-cli batch): the jobs file and batch folder, and the
# executors behind one interface (local processes, a Slurm job array). Plain C++ and POSIX: it
# starts fivrs-cli processes and never links the libraries they use.
add_library(fivrs_batch STATIC
  BatchJobs.cpp BatchJobs.h
  Process.cpp Process.h
  Executor.h
  LocalExecutor.cpp LocalExecutor.h
  SlurmExecutor.cpp SlurmExecutor.h
  BatchRunner.cpp BatchRunner.h)
fivrs_module_headers(fivrs_batch batch)
target_link_libraries(fivrs_batch PRIVATE nlohmann_json::nlohmann_json)
