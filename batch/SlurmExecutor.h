#pragma once
// Runs a batch's jobs on a Slurm cluster as one job array: a task script (in the batch folder)
// maps each array index to a job and runs fivrs-cli with that job's command line, writing its
// stdout, stderr and exit code into the batch folder itself (so the outcome does not depend on
// the cluster keeping accounting); `sbatch --parsable --array=0-(n-1)` submits it, `squeue`
// is polled until no task is left, and `scontrol show job` gives the final state of tasks that
// wrote no exit code (cancelled, timed out, node failure). Without accounting (sacct has nothing)
// that is all a cluster says, and it is enough.
#include <functional>
#include <string>

#include "Executor.h"

namespace fivrs::batch {

struct SlurmOptions {
  std::string cli;        // the fivrs-cli the tasks run (on a shared file system)
  std::string partition;  // "" : the cluster's default
  int cpusPerTask = 1;
  std::string timeLimit;  // sbatch --time, "" : the partition's
  double pollSeconds = 1.0;
  // Told whenever the number of tasks still pending or running changes (a line for a person).
  std::function<void(const std::string&)> progress;
};

class SlurmExecutor : public Executor {
 public:
  explicit SlurmExecutor(SlurmOptions options);
  std::string name() const override { return "slurm"; }
  std::vector<JobOutcome> run(const std::vector<Job>& jobs, const std::vector<int>& which,
                              const BatchState& state) override;
  std::string schedulerJobId() const override { return jobId_; }

  // The task script for `which` (array index n runs jobs[which[n]]); public for the tests.
  static std::string taskScript(const std::vector<Job>& jobs, const std::vector<int>& which,
                                const BatchState& state, const std::string& cli);

 private:
  std::string submit(const std::string& script, std::size_t tasks, const std::string& logs);
  void waitUntilGone() const;
  std::vector<std::pair<int, std::string>> finalStates() const;  // (array index, JobState)

  SlurmOptions options_;
  std::string jobId_;
};

}  // namespace fivrs::batch
