#pragma once
// Runs a batch's jobs on this machine: up to `workers` fivrs-cli processes at a time (default: one
// per core), each started as soon as another ends.
#include "Executor.h"

namespace fivrs::batch {

class LocalExecutor : public Executor {
 public:
  // cli: the fivrs-cli executable the jobs run. workers <= 0: one per core.
  LocalExecutor(std::string cli, int workers);
  std::string name() const override { return "local"; }
  std::vector<JobOutcome> run(const std::vector<Job>& jobs, const std::vector<int>& which,
                              const BatchState& state) override;
  int workers() const { return workers_; }

 private:
  std::string cli_;
  int workers_;
};

}  // namespace fivrs::batch
