#include "ThresholdEffect.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fivrs::editor {

const std::vector<ThresholdPreset>& boneThresholdPresets() {
  static const std::vector<ThresholdPreset> presets = {
      {"bone", "Bone (CT, 226 to 3071 HU)", 226, 3071},
      {"cortical-bone", "Cortical bone (adult CT, 662 to 1988 HU)", 662, 1988},
      {"cancellous-bone", "Cancellous bone (adult CT, 148 to 661 HU)", 148, 661},
  };
  return presets;
}

const ThresholdPreset* findThresholdPreset(const std::string& name) {
  for (const auto& p : boneThresholdPresets())
    if (p.name == name) return &p;
  return nullptr;
}

ThresholdEffect::ThresholdEffect(double low, double high) : low_(low), high_(high) {
  if (!std::isfinite(low) || !std::isfinite(high))
    throw std::invalid_argument("threshold bounds must be numbers");
  if (low > high) throw std::invalid_argument("threshold low bound is above the high bound");
}

std::string ThresholdEffect::describe() const {
  std::ostringstream s;
  s << "threshold " << low_ << ".." << high_;
  return s.str();
}

EffectResult ThresholdEffect::apply(const EffectInput& input, const Progress& progress) const {
  if (!input.intensity) throw std::invalid_argument("threshold needs the image the segmentation is drawn on");
  const ImageGeometry& g = input.segment.geometry();
  if (input.intensity->geometry().dims != g.dims)
    throw std::invalid_argument("the image and the segmentation are on different grids");
  EffectResult out{BinaryMask(g), {}};
  const std::size_t slice = static_cast<std::size_t>(g.dims[0]) * static_cast<std::size_t>(g.dims[1]);
  uint8_t* dst = out.segment.data();
  dispatchScalars(*input.intensity, [&](const auto* src) {
    for (int k = 0; k < g.dims[2]; ++k) {
      const std::size_t base = static_cast<std::size_t>(k) * slice;
      for (std::size_t n = base; n < base + slice; ++n) {
        const double v = static_cast<double>(src[n]);
        dst[n] = v >= low_ && v <= high_ ? 1 : 0;
      }
      progress.set(double(k + 1) / g.dims[2]);
    }
  });
  return out;
}

}  // namespace fivrs::editor
