#pragma once
// Child processes for the executors, by posix_spawn: no event loop and no QCoreApplication
// needed (fivrs-cli has neither), and each child's output goes straight into its files.
#include <sys/types.h>

#include <string>
#include <vector>

namespace fivrs::batch {

// Starts argv[0] (searched on PATH when it has no '/') with stdout and stderr written to these
// files (created or truncated; "" keeps the parent's). Returns the pid; throws
// std::runtime_error saying what could not be started.
pid_t spawnProcess(const std::vector<std::string>& argv, const std::string& stdoutPath,
                   const std::string& stderrPath);

// Waits for `pid` (WNOHANG when !block): true when it has ended, with its exit code in *exitCode
// (128 + signal when a signal ended it).
bool reapProcess(pid_t pid, bool block, int* exitCode);

struct CommandResult {
  int exitCode = -1;
  std::string out, err;
};
// Runs argv to its end and returns what it printed (small outputs: sbatch, squeue, scontrol).
CommandResult runCommand(const std::vector<std::string>& argv);

// The last `lines` lines of a text file ("" when it cannot be read), at most `maxBytes` bytes.
std::string tailOfFile(const std::string& path, int lines = 20, std::size_t maxBytes = 4096);

}  // namespace fivrs::batch
