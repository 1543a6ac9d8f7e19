#include "SyntheticIntensity.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace fivrs::autoseg {

double hounsfield(ImagingTissue tissue) {
  switch (tissue) {
    case ImagingTissue::Air: return -1000;
    case ImagingTissue::Bone: return 1500;
    case ImagingTissue::Fluid: return 10;
    case ImagingTissue::SoftTissue: return 40;
    case ImagingTissue::Vessel: return 50;
  }
  return 40;
}

namespace {

// Lowercase words of a name split at anything that is not a letter ("Sinus_+_Dura" -> sinus, dura).
std::vector<std::string> words(const std::string& name) {
  std::vector<std::string> out;
  std::string w;
  for (char c : name + " ") {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!w.empty()) {
      out.push_back(w);
      w.clear();
    }
  }
  return out;
}

bool hasAny(const std::vector<std::string>& ws, std::initializer_list<const char*> keys) {
  for (const auto& w : ws)
    for (const char* k : keys)
      if (w == k) return true;
  return false;
}

}  // namespace

ImagingTissue imagingTissueForName(const std::string& segmentName) {
  const auto ws = words(segmentName);
  // Nerves first: "Superior_Vestibular_Nerve" and "Cochlear_Nerve" are nerves, not fluid.
  if (hasAny(ws, {"nerve", "nerves", "chorda"})) return ImagingTissue::SoftTissue;
  if (hasAny(ws, {"empty", "air", "eac", "canal"}) && !hasAny(ws, {"semicircular", "carotid"}))
    return ImagingTissue::Air;
  if (hasAny(ws, {"bone", "malleus", "incus", "stapes", "ossicle", "ossicles", "tegmen", "cortex"}))
    return ImagingTissue::Bone;
  if (hasAny(ws, {"labyrinth", "cochlea", "vestibule", "semicircular", "aqueduct", "iac"}))
    return ImagingTissue::Fluid;
  if (hasAny(ws, {"ica", "carotid", "sinus", "dura", "jugular", "vein", "artery", "vessel"}))
    return ImagingTissue::Vessel;
  return ImagingTissue::SoftTissue;
}

Volume synthesizeIntensity(const Segmentation& labels) {
  Volume out(labels.geometry(), ScalarType::Float32);
  const float air = static_cast<float>(hounsfield(ImagingTissue::Air));
  float* dst = out.data<float>();
  std::fill(dst, dst + out.voxelCount(), air);
  for (int l = 0; l < labels.layerCount(); ++l) {
    std::array<float, 256> lut;
    std::array<bool, 256> known{};
    lut.fill(air);
    for (const Segment& s : labels.segments())
      if (s.layer == l && s.labelValue > 0 && s.labelValue < 256) {
        lut[static_cast<std::size_t>(s.labelValue)] = static_cast<float>(hounsfield(imagingTissueForName(s.name)));
        known[static_cast<std::size_t>(s.labelValue)] = true;
      }
    const uint8_t* src = labels.layer(l).data<uint8_t>();
    for (std::size_t n = 0; n < out.voxelCount(); ++n)
      if (src[n] != 0 && known[src[n]]) dst[n] = lut[src[n]];
  }
  return out;
}

}  // namespace fivrs::autoseg
