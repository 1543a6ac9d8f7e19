#pragma once
// Threshold: the segment becomes the voxels whose intensity lies in [low, high] (inclusive), as
// 3D Slicer's Threshold effect applies it (it replaces the segment; masking still applies).
#include <string>
#include <vector>

#include "Effect.h"

namespace fivrs::editor {

// Named HU ranges for CT. The numbers are Materialise Mimics' predefined CT thresholds ("Bone
// (CT)" 226..3071, "Compact Bone (Adult CT)" 662..1988, "Spongial Bone (Adult CT)" 148..661) as the
// 3D-printing and surgical-planning literature reproduces them; 3071 is the top of a 12-bit CT's
// range (4095 - 1024). They were taken from that literature, not from a Mimics manual. They assume
// a calibrated CT in Hounsfield units; cone-beam CT grey values are not HU and need their own range.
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
