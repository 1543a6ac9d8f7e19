#include "BatchCommand.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>

#include "CliFail.h"
#include "batch/BatchRunner.h"
#include "batch/LocalExecutor.h"
#include "batch/SlurmExecutor.h"

const char* const kBatchUsage =
    "  batch JOBS.json [--executor local|slurm] [--workers N] [--partition P] [--cpus-per-task N]\n"
    "        [--time LIMIT] [--resume]     run a list of fivrs-cli jobs on this machine (N workers,\n"
    "                                      default one per core) or as a Slurm job array\n";

using fivrs::cli::fail;

namespace {

// The jobs run this very fivrs-cli (not one found on PATH): the batch and its jobs are one build.
std::string thisExecutable() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

bool positiveInt(const std::string& text, int* value) {
  try {
    std::size_t used = 0;
    *value = std::stoi(text, &used);
    return used == text.size() && *value > 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

int runBatchWith(const std::vector<std::string>& args, const std::string& cli) {
  std::string jobs, executor = "local";
  int workers = 0;
  fivrs::batch::SlurmOptions slurm;
  bool resume = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](std::string* into) {
      if (i + 1 >= args.size()) return false;
      *into = args[++i];
      return true;
    };
    std::string v;
    if (a == "--resume") {
      resume = true;
    } else if (a == "--executor") {
      if (!value(&executor) || (executor != "local" && executor != "slurm"))
        return fail("--executor is local or slurm");
    } else if (a == "--workers" || a == "--cpus-per-task") {
      int n = 0;
      if (!value(&v) || !positiveInt(v, &n)) return fail(a + " needs a whole number above 0");
      (a == "--workers" ? workers : slurm.cpusPerTask) = n;
    } else if (a == "--partition" || a == "--time") {
      if (!value(a == "--partition" ? &slurm.partition : &slurm.timeLimit)) return fail(a + " needs a value");
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown option '" + a + "' for batch; see fivrs-cli --help");
    } else if (jobs.empty()) {
      jobs = a;
    } else {
      return fail("batch takes one JOBS.json (got '" + jobs + "' and '" + a + "')");
    }
  }
  if (jobs.empty()) return fail("batch needs JOBS.json, the list of jobs");
  if (cli.empty()) return fail("cannot find this fivrs-cli's own path (/proc/self/exe) to run the jobs with");
  if (executor == "local" && (!slurm.partition.empty() || !slurm.timeLimit.empty()))
    return fail("--partition and --time are for --executor slurm");
  if (executor == "slurm" && workers > 0) return fail("--workers is for --executor local (Slurm places the tasks)");
  std::unique_ptr<fivrs::batch::Executor> run;
  if (executor == "local") {
    run = std::make_unique<fivrs::batch::LocalExecutor>(cli, workers);
  } else {
    slurm.cli = cli;
    slurm.progress = [](const std::string& line) { std::cerr << line << "\n"; };
    run = std::make_unique<fivrs::batch::SlurmExecutor>(slurm);
  }
  const fivrs::batch::BatchSummary summary = fivrs::batch::runBatch(jobs, *run, resume);
  std::cout << summary.toJson() << "\n";
  for (const auto& f : summary.failed)
    std::cerr << "job " << f.job << " failed; rerun with --resume once fixed: " << f.logTail << "\n";
  return summary.ok() ? 0 : 1;
}

int runBatch(const std::vector<std::string>& args) { return runBatchWith(args, thisExecutable()); }
