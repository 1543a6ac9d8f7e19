// fivrs-cli-heavy.so: the commands of HeavyCommands.h behind one C entry that fivrs-cli dlopen()s.
#include <exception>
#include <new>
#include <type_traits>
#include <string>
#include <vector>

#include "CliFail.h"
#include "DrillCommand.h"
#include "HeavyCommands.h"
#include "MetricsCommand.h"
#include "ReferenceCommand.h"
#include "RenderCommand.h"
#include "ReportCommand.h"
#include "ReplayCommand.h"
#include "StudyCommand.h"

extern "C" __attribute__((visibility("default"))) int fivrs_cli_run_heavy(const char* command, int argc,
                                                                          const char* const* argv) {
  using fivrs::cli::fail;
  const std::string name = command;
  try {
    const std::vector<std::string> args(argv, argv + argc);
    if (name == "render") return runRender(args);
    if (name == "drill") return runDrill(args);
    if (name == "replay") return runReplay(args);
    if (name == "metrics") return runMetrics(args);
    if (name == "study") return runStudy(args);
    if (name == "report") return runReport(args);
    if (name == "reference") return runReference(args);
    return fail("unknown command '" + name + "'; see fivrs-cli --help");
  } catch (const std::bad_alloc&) {
    return fail("out of memory while running '" + name + "'; close other programs or use a smaller data set");
  } catch (const std::exception& e) {
    return fail(std::string("'") + name + "' failed: " + e.what());
  }
}

// The entry's type is the one fivrs-cli calls it through.
static_assert(std::is_same_v<decltype(&fivrs_cli_run_heavy), fivrs::cli::HeavyEntry>);
