#pragma once
// fivrs-cli batch JOBS.json [--executor local|slurm] [--workers N] [--partition P] [--resume]
// (INTERFACES.md): runs every job of JOBS.json as this fivrs-cli, locally or as a Slurm job
// array (batch/), and prints the JSON summary; exit 0 only when every job is done.
#include <string>
#include <vector>

int runBatch(const std::vector<std::string>& args);
// The same with the fivrs-cli the jobs run given (the tests run batch in-process, from a binary
// that is not fivrs-cli).
int runBatchWith(const std::vector<std::string>& args, const std::string& cli);
extern const char* const kBatchUsage;
