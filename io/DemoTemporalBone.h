#pragma once
// The built-in procedural temporal-bone phantom behind "demo:temporal-bone": a right temporal bone
// (CT in Hounsfield units plus a one-layer label map with the FIVRS segment names and colours),
// generated from an analytic anatomy defined in millimetres so that every voxel size shows the same
// anatomy. No data files, deterministic to the byte: the workstation opens it at every start and
// tests and recordings compare against it.
#include <memory>
#include <string>

#include "core/Dataset.h"

namespace fivrs {

struct DemoOptions {
  double spacingMm = 0.2;  // isotropic voxel size, 0.05..1 mm
};

// Accepted spacing range: below 0.05 mm the 40 mm cube needs > 1.5 GB, above 1 mm the facial nerve
// (1.2 mm) disappears.
constexpr double kDemoMinSpacingMm = 0.05;
constexpr double kDemoMaxSpacingMm = 1.0;

// True when the path names a built-in demo ("demo:..."), whether or not the demo exists.
bool isDemoUri(const std::string& path);

// Parses "demo:temporal-bone" or "demo:temporal-bone?spacing=0.1". On failure returns false and
// sets *error (if given) to a message for the user, e.g. "unknown demo 'x': use
// demo:temporal-bone" or "spacing must be between 0.05 and 1 mm"; *out is then left unchanged.
bool parseDemoUri(const std::string& uri, DemoOptions* out, std::string* error);

// The canonical URI for these options: "demo:temporal-bone" at the default spacing, otherwise
// "demo:temporal-bone?spacing=0.1" (shortest round-trip number, locale independent).
std::string demoUri(const DemoOptions& options);

// Builds the phantom: a 40 mm cube of round(40 / spacing)^3 voxels centred on LPS (0, 0, 0),
// identity direction (i -> patient left, j -> posterior, k -> superior), int16 CT and a uint8 label
// layer on the same grid. The spacing is clamped to the accepted range. Takes ~0.3 s at 0.2 mm.
std::shared_ptr<Dataset> makeDemoTemporalBone(const DemoOptions& options = {});

}  // namespace fivrs
