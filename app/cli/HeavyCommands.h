#pragma once
// The commands that need VTK, the drilling engine or HDF5 (render, drill, replay, metrics) live
// in a module, fivrs-cli-heavy.so beside the executable, that fivrs-cli loads only when one of
// them runs: the light commands (info, convert, pacs, edit) then start without mapping and
// relocating VTK, HDF5, MPI and the rest (the dynamic loader's symbol lookups were most of
// fivrs-cli's start time, see bench cli_help_ms).
#include <string>
#include <vector>

namespace fivrs::cli {

// Whether COMMAND is one of the module's commands.
bool isHeavyCommand(const std::string& command);

// Loads the module (once) and runs COMMAND with ARGS (the words after it) there: its exit code,
// or 2 with one "error: ..." line when the module cannot be loaded.
int runHeavyCommand(const std::string& command, const std::vector<std::string>& args);

// The module's one exported entry: runs COMMAND with the ARGC words in ARGV, catching what the
// command throws as fivrs-cli's main does. C linkage, so that dlsym finds it by this name.
using HeavyEntry = int (*)(const char* command, int argc, const char* const* argv);
constexpr const char* kHeavyEntryName = "fivrs_cli_run_heavy";
constexpr const char* kHeavyModuleName = "fivrs-cli-heavy.so";

}  // namespace fivrs::cli
