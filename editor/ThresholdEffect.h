#pragma once
// Threshold: the segment becomes the voxels whose intensity lies in [low, high] (inclusive), as
// 3D Slicer's Threshold effect applies it (it replaces the segment; masking still applies).
#include <string>
#include <vector>

#include "Effect.h"

namespace fivrs::editor {

// Named HU ranges for CT. The numbers are the predefined CT thresholds of Materialise Mimics
// ("Bone (CT)", "Compact Bone (Adult CT)", "Spongial Bone (Adult CT)"), the set most cited for
// bone segmentation from CT in the 3D-printing and surgical-planning literature. They assume a
// calibrated CT in Hounsfield units; cone-beam CT grey values are not HU and need their own range.
struct ThresholdPreset {
  std::string name;   // "bone", "cortical-bone", "cancellous-bone"
  std::string label;  // what a panel shows
  double low = 0, high = 0;
};
const std::vector<ThresholdPreset>& boneThresholdPresets();
// The preset with this name, or nullptr.
const ThresholdPreset* findThresholdPreset(const std::string& name);

class ThresholdEffect : public Effect {
 public:
  // std::invalid_argument when low > high or either is not a number.
  ThresholdEffect(double low, double high);
  std::string describe() const override;
  bool needsIntensity() const override { return true; }
  EffectResult apply(const EffectInput& input, const Progress& progress) const override;

 private:
  double low_, high_;
};

}  // namespace fivrs::editor
