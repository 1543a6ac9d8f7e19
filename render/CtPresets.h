#pragma once
// Transfer-function presets for direct volume rendering of CT (values in HU), and the lookup
// table the shader reads them through.
#include <array>
#include <string>
#include <vector>

#include "RenderSettings.h"

namespace fivrs {

struct CtPreset {
  std::string name;   // stable key: settings files, --preset
  std::string label;  // what the Rendering dock shows
  std::vector<TransferPoint> points;  // sorted by value
};

const std::vector<CtPreset>& ctPresets();
// Null when no preset has that name.
const CtPreset* findCtPreset(const std::string& name);
// Comma-separated names, for error messages and --help.
std::string ctPresetNames();

// The transfer function a setting draws with: the user's edit, else the named preset, else bone.
std::vector<TransferPoint> effectiveTransfer(const RenderSettings& s);

// Colour and opacity of the transfer function at a value: linear between points, constant
// beyond the first and last. An empty function is transparent black.
TransferPoint evaluateTransfer(const std::vector<TransferPoint>& points, double value);

// 256 RGBA entries sampling the transfer function over [lo, hi] (the range the CT is packed into
// 8 bits with); the shader interpolates between entries.
using TransferTable = std::array<std::array<float, 4>, 256>;
TransferTable buildTransferTable(const std::vector<TransferPoint>& points, double lo, double hi);

}  // namespace fivrs
