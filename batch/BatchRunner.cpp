#include "BatchRunner.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "Process.h"

namespace fivrs::batch {

std::string BatchSummary::toJson(int indent) const {
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (const FailedJob& f : failed) failures.push_back({{"job", f.job}, {"log_tail", f.logTail}});
  nlohmann::ordered_json j;
  j["executor"] = executor;
  j["done"] = done;
  j["failed"] = failures;
  j["skipped"] = skipped;
  j["slurm_job_id"] = schedulerJobId.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(schedulerJobId);
  return j.dump(indent);
}

BatchSummary runBatch(const std::string& jobsPath, Executor& executor, bool resume) {
  const std::vector<Job> jobs = readJobs(jobsPath);
  const BatchState state(jobsPath);
  BatchSummary summary;
  summary.executor = executor.name();
  std::vector<int> pending;
  for (int i = 0; i < int(jobs.size()); ++i) {
    if (resume && state.isDone(i, jobs[std::size_t(i)])) {
      ++summary.skipped;
      continue;
    }
    state.forget(i);
    pending.push_back(i);
  }
  for (const JobOutcome& o : executor.run(jobs, pending, state)) {
    if (o.ok()) {
      state.markDone(o.job, jobs[std::size_t(o.job)]);
      ++summary.done;
      continue;
    }
    std::string tail = tailOfFile(state.logPath(o.job));
    const std::string how = o.exitCode >= 0 ? "exit code " + std::to_string(o.exitCode) : o.state;
    summary.failed.push_back({o.job, tail.empty() ? "(" + how + ", nothing on stderr)" : tail});
  }
  summary.schedulerJobId = executor.schedulerJobId();
  std::sort(summary.failed.begin(), summary.failed.end(), [](const FailedJob& a, const FailedJob& b) { return a.job < b.job; });
  return summary;
}

}  // namespace fivrs::batch
