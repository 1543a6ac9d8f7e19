#pragma once
// Batch executors behind one interface (ARCHITECTURE.md): each runs the given jobs of a batch as
// `fivrs-cli ARGS...` processes, leaves per job its stdout, stderr and exit code in the batch
// folder (BatchState) and says how each ended. LocalExecutor runs them on this machine,
// SlurmExecutor as one `sbatch --array` job on a cluster.
#include <string>
#include <vector>

#include "BatchJobs.h"

namespace fivrs::batch {

struct JobOutcome {
  int job = 0;
  int exitCode = -1;   // -1: the job never reported one (killed, never started...)
  std::string state;   // "done", "failed", or the scheduler's final state (CANCELLED, TIMEOUT...)
  bool ok() const { return exitCode == 0; }
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual std::string name() const = 0;
  // Runs jobs[i] for every i in `which`; returns one outcome per i. Throws std::runtime_error
  // when the executor itself fails (no sbatch, a submission refused), with what to do.
  virtual std::vector<JobOutcome> run(const std::vector<Job>& jobs, const std::vector<int>& which,
                                      const BatchState& state) = 0;
  // The scheduler's id of the last submission ("" for the local executor).
  virtual std::string schedulerJobId() const { return {}; }
};

}  // namespace fivrs::batch
