#pragma once
// fivrs-cli drill PATH --scenario SCENARIO.json --out DIR [--realtime] [--save-result FILE.seg.nrrd]
//   [--json]: runs a scripted session through the real simulation loop, records it, prints the
// summary (INTERFACES.md).
#include <string>
#include <vector>

int runDrill(const std::vector<std::string>& args);
extern const char* const kDrillUsage;
