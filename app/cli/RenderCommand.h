#pragma once
// fivrs-cli render PATH --out FILE.png [--size WxH] [--preset NAME] [--smoothing N]
//   [--shadows on|off] [...]: renders a data set offscreen through the 3D view's scene code
// (vtk_ext/VolumeScene) and writes a PNG. INTERFACES.md has the contract; --help lists the rest.
#include <string>
#include <vector>

// ARGS are the words after "render". Returns 0, or 2 with one "error: ..." line on stderr.
int runRender(const std::vector<std::string>& args);

// The usage line for fivrs-cli --help.
extern const char* const kRenderUsage;
