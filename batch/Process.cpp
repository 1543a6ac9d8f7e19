#include "Process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace fivrs::batch {

pid_t spawnProcess(const std::vector<std::string>& argv, const std::string& stdoutPath,
                   const std::string& stderrPath) {
  if (argv.empty()) throw std::runtime_error("no program to start");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // No O_CLOEXEC: glibc closes the target descriptor first, so the open lands on it directly and
  // would be closed again at exec.
  const int flags = O_WRONLY | O_CREAT | O_TRUNC;
  if (!stdoutPath.empty()) posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdoutPath.c_str(), flags, 0644);
  if (!stderrPath.empty()) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderrPath.c_str(), flags, 0644);
  // Nothing to read: a job that asks for input must not wait for the batch's terminal.
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start '" + argv[0] + "': " + std::strerror(error));
  return pid;
}

bool reapProcess(pid_t pid, bool block, int* exitCode) {
  int status = 0;
  pid_t got;
  do {
    got = ::waitpid(pid, &status, block ? 0 : WNOHANG);
  } while (got < 0 && errno == EINTR);
  if (got == 0) return false;
  if (got < 0) {
    *exitCode = 127;  // not our child any more: nothing to wait for
    return true;
  }
  *exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return true;
}

namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A temporary file name for a command's output; removed by the caller.
std::string temporaryFile() {
  const char* dir = std::getenv("TMPDIR");
  std::string path = std::string(dir && *dir ? dir : "/tmp") + "/fivrs-batch-XXXXXX";
  const int fd = ::mkstemp(path.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file in " + path + ": " + std::strerror(errno));
  ::close(fd);
  return path;
}

}  // namespace

CommandResult runCommand(const std::vector<std::string>& argv) {
  const std::string out = temporaryFile(), err = temporaryFile();
  CommandResult r;
  try {
    const pid_t pid = spawnProcess(argv, out, err);
    reapProcess(pid, true, &r.exitCode);
  } catch (...) {
    std::remove(out.c_str());
    std::remove(err.c_str());
    throw;
  }
  r.out = readAll(out);
  r.err = readAll(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

std::string tailOfFile(const std::string& path, int lines, std::size_t maxBytes) {
  std::string text = readAll(path);
  if (text.size() > maxBytes) text = text.substr(text.size() - maxBytes);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  std::size_t start = text.size();
  for (int n = 0; n < lines; ++n) {
    const std::size_t nl = start == 0 ? std::string::npos : text.rfind('\n', start - 1);
    if (nl == std::string::npos) return text;
    start = nl;
  }
  return text.substr(start + 1);
}

}  // namespace fivrs::batch
