// fivrs-cli's side of HeavyCommands.h: finds fivrs-cli-heavy.so beside the running executable
// (not on a search path, so that a build's fivrs-cli never runs another build's module) and
// calls its entry.
#include <dlfcn.h>

#include <filesystem>
#include <system_error>

#include "CliFail.h"
#include "HeavyCommands.h"

namespace fivrs::cli {

bool isHeavyCommand(const std::string& command) {
  return command == "render" || command == "drill" || command == "replay" || command == "metrics" || command == "study" ||
         command == "report" || command == "reference";
}

int runHeavyCommand(const std::string& command, const std::vector<std::string>& args) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return fail("cannot find where fivrs-cli is installed (/proc/self/exe: " + ec.message() + ")");
  const std::string module = (exe.parent_path() / kHeavyModuleName).string();
  // RTLD_LOCAL: the module's own copies of the libraries stay its own; RTLD_NOW: a broken module
  // fails here, with a message, not in the middle of a command.
  void* handle = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    return fail("cannot load '" + module + "' for '" + command + "': " + (why ? why : "unknown error") +
                "; rebuild or reinstall fivrs-cli together with it");
  }
  const auto entry = reinterpret_cast<HeavyEntry>(dlsym(handle, kHeavyEntryName));
  if (!entry) return fail("'" + module + "' has no entry " + kHeavyEntryName + "; it does not belong to this fivrs-cli, rebuild both");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  // The module is never unloaded: VTK and HDF5 register exit handlers that must still find it.
  return entry(command.c_str(), static_cast<int>(argv.size()), argv.data());
}

}  // namespace fivrs::cli
