#include "BatchJobs.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

namespace fivrs::batch {

namespace fs = std::filesystem;

const std::vector<std::string>& jobKinds() {
  static const std::vector<std::string> kinds{"dataset", "study", "autoseg", "convert", "metrics"};
  return kinds;
}

std::vector<Job> readJobs(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the jobs file '" + path + "'");
  nlohmann::json doc;
  try {
    in >> doc;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + " is not JSON (" + e.what() + ")");
  }
  if (!doc.is_object() || !doc.contains("jobs") || !doc["jobs"].is_array())
    throw std::runtime_error(path + ": needs {\"jobs\": [ {\"kind\": ..., \"args\": [...]} ]}");
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < doc["jobs"].size(); ++i) {
    const nlohmann::json& j = doc["jobs"][i];
    const std::string where = path + ": job " + std::to_string(i);
    if (!j.is_object() || !j.contains("kind") || !j["kind"].is_string())
      throw std::runtime_error(where + " has no \"kind\" (one of dataset, study, autoseg, convert, metrics)");
    Job job;
    job.kind = j["kind"].get<std::string>();
    const auto& kinds = jobKinds();
    if (std::find(kinds.begin(), kinds.end(), job.kind) == kinds.end())
      throw std::runtime_error(where + ": kind '" + job.kind + "' is not one of dataset, study, autoseg, convert, metrics");
    if (!j.contains("args") || !j["args"].is_array() || j["args"].empty())
      throw std::runtime_error(where + " needs \"args\", the fivrs-cli command line (starting with '" + job.kind + "')");
    for (const nlohmann::json& a : j["args"]) {
      if (!a.is_string()) throw std::runtime_error(where + ": every entry of \"args\" must be a string");
      job.args.push_back(a.get<std::string>());
    }
    if (job.args.front() != job.kind)
      throw std::runtime_error(where + ": args start with '" + job.args.front() + "', not with its kind '" + job.kind + "'");
    jobs.push_back(std::move(job));
  }
  if (jobs.empty()) throw std::runtime_error(path + " holds no jobs");
  return jobs;
}

std::string commandLine(const Job& job) { return nlohmann::json(job.args).dump(); }

BatchState::BatchState(const std::string& jobsPath) {
  const fs::path jobs = fs::absolute(jobsPath);
  folder_ = (jobs.parent_path() / (jobs.stem().string() + ".batch")).string();
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw std::runtime_error("cannot create the batch folder " + folder_ + ": " + ec.message());
}

std::string BatchState::file(int job, const char* suffix) const {
  return folder_ + "/job_" + std::to_string(job) + suffix;
}

bool BatchState::isDone(int job, const Job& j) const {
  std::ifstream in(donePath(job));
  if (!in) return false;
  std::stringstream s;
  s << in.rdbuf();
  return s.str() == commandLine(j) + "\n" && exitCode(job) == 0;
}

void BatchState::forget(int job) const {
  std::error_code ec;
  for (const std::string& p : {donePath(job), exitPath(job), outPath(job), logPath(job)}) fs::remove(p, ec);
}

std::optional<int> BatchState::exitCode(int job) const {
  std::ifstream in(exitPath(job));
  int code = 0;
  if (!(in >> code)) return std::nullopt;
  return code;
}

// Written to a temporary name and renamed, as the Slurm task does: a reader never sees half.
static void writeAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + temporary);
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot write " + path + ": " + ec.message());
}

void BatchState::writeExitCode(int job, int code) const { writeAtomically(exitPath(job), std::to_string(code) + "\n"); }

void BatchState::markDone(int job, const Job& j) const { writeAtomically(donePath(job), commandLine(j) + "\n"); }

}  // namespace fivrs::batch
