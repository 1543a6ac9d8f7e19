#include "LocalExecutor.h"

#include <sys/types.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>
#include <utility>

#include "Process.h"

namespace fivrs::batch {

LocalExecutor::LocalExecutor(std::string cli, int workers) : cli_(std::move(cli)), workers_(workers) {
  if (workers_ <= 0) workers_ = std::max(1, int(std::thread::hardware_concurrency()));
}

std::vector<JobOutcome> LocalExecutor::run(const std::vector<Job>& jobs, const std::vector<int>& which,
                                           const BatchState& state) {
  struct Running {
    int job;
    pid_t pid;
  };
  std::vector<JobOutcome> outcomes;
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < which.size() || !running.empty()) {
    while (next < which.size() && int(running.size()) < workers_) {
      const int job = which[next++];
      std::vector<std::string> argv{cli_};
      argv.insert(argv.end(), jobs[std::size_t(job)].args.begin(), jobs[std::size_t(job)].args.end());
      try {
        running.push_back({job, spawnProcess(argv, state.outPath(job), state.logPath(job))});
      } catch (const std::exception& e) {
        // Said where a failed job's reason is looked for.
        std::ofstream(state.logPath(job)) << e.what() << "\n";
        state.writeExitCode(job, 127);
        outcomes.push_back({job, 127, "failed"});
      }
    }
    bool ended = false;
    for (std::size_t n = 0; n < running.size();) {
      int code = -1;
      if (reapProcess(running[n].pid, false, &code)) {
        state.writeExitCode(running[n].job, code);
        outcomes.push_back({running[n].job, code, code == 0 ? "done" : "failed"});
        running.erase(running.begin() + std::ptrdiff_t(n));
        ended = true;
      } else {
        ++n;
      }
    }
    if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return outcomes;
}

}  // namespace fivrs::batch
