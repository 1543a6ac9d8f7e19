#pragma once
// One run of a batch (fivrs-cli batch): the jobs of JOBS.json not done yet (all of them unless
// resuming) through an executor, and the summary INTERFACES.md fixes:
// {"executor": "...", "done": n, "failed": [ {"job": i, "log_tail": "..."} ], "skipped": n,
//  "slurm_job_id": "..."}.
#include <string>
#include <vector>

#include "Executor.h"

namespace fivrs::batch {

struct FailedJob {
  int job = 0;
  std::string logTail;  // the end of its stderr, or what the scheduler said
};

struct BatchSummary {
  std::string executor;
  int done = 0;      // ran now and ended with exit code 0
  std::vector<FailedJob> failed;
  int skipped = 0;   // done in an earlier run (--resume)
  std::string schedulerJobId;  // slurm_job_id; null in the JSON when "" (local)
  bool ok() const { return failed.empty(); }
  std::string toJson(int indent = 2) const;
};

// resume: jobs whose done marker matches their command line are skipped; otherwise every job
// runs again.
BatchSummary runBatch(const std::string& jobsPath, Executor& executor, bool resume);

}  // namespace fivrs::batch
