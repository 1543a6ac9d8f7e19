#include "SlurmExecutor.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "Process.h"

namespace fivrs::batch {

namespace {

// One word for bash, whatever it holds.
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? "(no message)" : line;
}

}  // namespace

SlurmExecutor::SlurmExecutor(SlurmOptions options) : options_(std::move(options)) {}

std::string SlurmExecutor::taskScript(const std::vector<Job>& jobs, const std::vector<int>& which,
                                      const BatchState& state, const std::string& cli) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
       "# fivrs-cli batch: Slurm array task N runs one job of the batch (the cases below), writing\n"
       "# its stdout, stderr and exit code into the batch folder.\n"
       "state="
    << shellQuoted(state.folder()) << "\n"
    << "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t n = 0; n < which.size(); ++n) {
    s << "  " << n << ") job=" << which[n] << "; set --";
    for (const std::string& a : jobs[std::size_t(which[n])].args) s << " " << shellQuoted(a);
    s << " ;;\n";
  }
  s << "  *) echo \"no job for array task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\n"
       "esac\n"
    << shellQuoted(cli)
    << " \"$@\" >\"$state/job_$job.out\" 2>\"$state/job_$job.log\"\n"
       "rc=$?\n"
       "printf '%d\\n' \"$rc\" >\"$state/job_$job.exit.tmp\" && mv -f \"$state/job_$job.exit.tmp\" \"$state/job_$job.exit\"\n"
       "exit \"$rc\"\n";
  return s.str();
}

std::string SlurmExecutor::submit(const std::string& script, std::size_t tasks, const std::string& logs) {
  std::vector<std::string> argv{"sbatch", "--parsable", "--array=0-" + std::to_string(tasks - 1),
                                "--job-name=fivrs-batch", "--cpus-per-task=" + std::to_string(options_.cpusPerTask),
                                "--output=" + logs + "/task_%A_%a.log"};
  if (!options_.partition.empty()) argv.push_back("--partition=" + options_.partition);
  if (!options_.timeLimit.empty()) argv.push_back("--time=" + options_.timeLimit);
  argv.push_back(script);
  CommandResult r;
  try {
    r = runCommand(argv);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + "; the slurm executor needs sbatch, squeue and scontrol on PATH");
  }
  if (r.exitCode != 0) throw std::runtime_error("sbatch refused the batch: " + firstLine(r.err));
  // --parsable: "JOBID" or "JOBID;CLUSTER".
  const std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch printed '" + firstLine(r.out) + "', not a job id");
  return id;
}

// squeue -r lists an array's tasks, one a line, while any is pending or running; then nothing (or,
// once the controller has forgotten the job, refuses the id).
void SlurmExecutor::waitUntilGone() const {
  const auto pause = std::chrono::duration<double>(options_.pollSeconds);
  int failures = 0;
  long lastLeft = -1;
  for (;;) {
    const CommandResult r = runCommand({"squeue", "-h", "-r", "-j", jobId_, "-o", "%i %T"});
    if (r.exitCode == 0 && r.out.find_first_not_of(" \n") == std::string::npos) return;
    const long left = long(std::count(r.out.begin(), r.out.end(), '\n'));
    if (r.exitCode == 0 && left != lastLeft && options_.progress) {
      options_.progress("Slurm job " + jobId_ + ": " + std::to_string(left) + " task(s) pending or running");
      lastLeft = left;
    }
    if (r.exitCode != 0) {
      if (r.err.find("Invalid job id") != std::string::npos) return;
      // The controller may be briefly unreachable: give up only when it stays so.
      if (++failures >= 30) throw std::runtime_error("squeue keeps failing for job " + jobId_ + ": " + firstLine(r.err));
    } else {
      failures = 0;
    }
    std::this_thread::sleep_for(pause);
  }
}

// "scontrol show job ID" prints one record per array task: ArrayTaskId=N ... JobState=S.
std::vector<std::pair<int, std::string>> SlurmExecutor::finalStates() const {
  const CommandResult r = runCommand({"scontrol", "show", "job", jobId_});
  std::vector<std::pair<int, std::string>> states;
  if (r.exitCode != 0) return states;
  static const std::regex task(R"(ArrayTaskId=(\d+))"), jobState(R"(JobState=(\S+))");
  std::istringstream records(r.out);
  std::string record, line;
  const auto take = [&] {
    std::smatch t, s;
    if (std::regex_search(record, t, task) && std::regex_search(record, s, jobState))
      states.emplace_back(std::stoi(t[1]), s[1]);
    record.clear();
  };
  while (std::getline(records, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) take();
    else record += line + "\n";
  }
  take();
  return states;
}

std::vector<JobOutcome> SlurmExecutor::run(const std::vector<Job>& jobs, const std::vector<int>& which,
                                           const BatchState& state) {
  if (which.empty()) return {};
  namespace fs = std::filesystem;
  const std::string logs = state.folder() + "/slurm";
  fs::create_directories(logs);
  const std::string script = logs + "/tasks.sh";
  {
    std::ofstream out(script, std::ios::trunc);
    out << taskScript(jobs, which, state, options_.cli);
    if (!out) throw std::runtime_error("cannot write the task script " + script);
  }
  ::chmod(script.c_str(), 0755);
  jobId_ = submit(script, which.size(), logs);
  waitUntilGone();
  std::map<int, std::string> slurmState;
  for (const auto& [index, s] : finalStates()) slurmState[index] = s;
  std::vector<JobOutcome> outcomes;
  for (std::size_t n = 0; n < which.size(); ++n) {
    const int job = which[n];
    JobOutcome o;
    o.job = job;
    // The task's own exit code file first: it is there whatever the cluster remembers.
    if (const auto code = state.exitCode(job)) {
      o.exitCode = *code;
      o.state = *code == 0 ? "done" : "failed";
    } else {
      const auto s = slurmState.find(int(n));
      o.state = s != slurmState.end() ? s->second : "unknown (no exit code and no Slurm record)";
      // Where the task's own log is missing, the reason is in Slurm's output for the task.
      const std::string slurmLog = logs + "/task_" + jobId_ + "_" + std::to_string(n) + ".log";
      if (!fs::exists(state.logPath(job)) && fs::exists(slurmLog)) fs::copy_file(slurmLog, state.logPath(job));
    }
    outcomes.push_back(o);
  }
  return outcomes;
}

}  // namespace fivrs::batch
