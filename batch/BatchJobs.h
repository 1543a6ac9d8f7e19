#pragma once
// A batch of fivrs-cli jobs (INTERFACES.md `fivrs-cli batch`): JOBS.json holds
// {"jobs": [ {"kind": "dataset|study|autoseg|convert|metrics", "args": [command line]} ]}, each
// job a fivrs-cli command line whose first word is its kind. BatchState keeps, in a folder beside
// JOBS.json, what each job printed and how it ended, so that a batch can be resumed.
#include <optional>
#include <string>
#include <vector>

namespace fivrs::batch {

struct Job {
  std::string kind;
  std::vector<std::string> args;  // args[0] == kind
};

// The job kinds a batch may hold.
const std::vector<std::string>& jobKinds();

// Throws std::runtime_error naming the file and what is wrong (not JSON, no "jobs" list, a job
// without kind or args, an unknown kind, args that do not start with the kind).
std::vector<Job> readJobs(const std::string& path);

// The batch folder "<JOBS stem>.batch" beside JOBS.json. Per job i: job_i.out (its stdout),
// job_i.log (its stderr), job_i.exit (its exit code, written by whatever ran it, the Slurm task
// included) and job_i.done (written once it ended with 0; it holds the job's command line, so a
// job whose line changed in JOBS.json since is not taken as done).
class BatchState {
 public:
  explicit BatchState(const std::string& jobsPath);  // creates the folder; throws when it cannot
  const std::string& folder() const { return folder_; }
  std::string outPath(int job) const { return file(job, ".out"); }
  std::string logPath(int job) const { return file(job, ".log"); }
  std::string exitPath(int job) const { return file(job, ".exit"); }
  std::string donePath(int job) const { return file(job, ".done"); }

  bool isDone(int job, const Job& j) const;
  // Before a job runs: forgets how it ended last time and what it printed.
  void forget(int job) const;
  // The exit code job_i.exit holds; nullopt when there is none (the job did not end).
  std::optional<int> exitCode(int job) const;
  void writeExitCode(int job, int code) const;
  void markDone(int job, const Job& j) const;

 private:
  std::string file(int job, const char* suffix) const;
  std::string folder_;
};

// The command line as one text (the done marker's content).
std::string commandLine(const Job& job);

}  // namespace fivrs::batch
