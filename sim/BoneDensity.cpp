#include "BoneDensity.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fivrs::sim {

namespace {


bool feelsDensity(TissueMaterial m) { return m == TissueMaterial::Bone || m == TissueMaterial::OticCapsule; }

// Histogram bins of 1 HU over the range a CT stores (12 bits above -1024); values beyond it
// count in the end bins, which the curve treats alike anyway.
constexpr int kLowestHu = -1024;
constexpr int kBins = 4096 + 1024;
int binOf(double hu) { return std::clamp(int(std::lround(hu)) - kLowestHu, 0, kBins - 1); }

}  // namespace

std::string huText(double hu) {
  std::ostringstream s;
  s << std::lround(hu);
  return s.str();
}

const std::vector<DensityPoint>& densityHardnessCurve() {
  static const std::vector<DensityPoint> curve{{-1000, 0.03}, {-400, 0.06}, {0, 0.15},   {300, 0.40},
                                               {800, 0.70},   {1200, 1.00}, {1600, 1.20}, {2000, 1.40}};
  return curve;
}

double densityHardness(double hu) {
  const auto& c = densityHardnessCurve();
  if (!(hu > c.front().hu)) return c.front().hardness;  // NaN reads as air
  if (hu >= c.back().hu) return c.back().hardness;
  std::size_t i = 1;
  while (c[i].hu < hu) ++i;
  const double t = (hu - c[i - 1].hu) / (c[i].hu - c[i - 1].hu);
  return c[i - 1].hardness + t * (c[i].hardness - c[i - 1].hardness);
}

std::string hounsfieldProblem(const Dataset& d) {
  if (!d.image || d.image->geometry().voxelCount() == 0) return "there is no image";
  if (d.segmentation) {
    for (int l = 0; l < d.segmentation->layerCount(); ++l)
      if (d.segmentation->layerPtr(l) == d.image) return "the image is the segmentation's own label map";
    if (d.segmentation->geometry().voxelCount() != d.image->geometry().voxelCount())
      return "the image is not on the segmentation's grid";
  }
  // "OT" (other) is what a reader says when the file does not tell (NRRD, NIfTI): judge by values.
  const bool unknownModality = d.modality.empty() || d.modality == "OT";
  if (!unknownModality && d.modality != "CT") return "it is " + d.modality + ", not CT";
  if (d.image->scalarType() == ScalarType::UInt8) return "it holds 8-bit values, not Hounsfield units";
  if (unknownModality) {
    const auto [lo, hi] = d.image->range();
    if (lo > -500.0 || hi < 200.0)
      return "its values (" + huText(lo) + ".." + huText(hi) + ") are not a CT's Hounsfield units (air near -1000)";
  }
  return {};
}

std::vector<uint8_t> densityHardnessScale(const Dataset& anatomy, const MaterialGrid& grid) {
  const auto& segments = grid.segments();
  const bool anyBone = std::any_of(segments.begin(), segments.end(), [](const SegmentMaterial& m) { return feelsDensity(m.material); });
  if (!anyBone || !hounsfieldProblem(anatomy).empty() || anatomy.image->geometry().voxelCount() != grid.voxelCount())
    return {};
  const std::size_t n = grid.voxelCount();
  const uint8_t* codes = grid.segmentCodes();
  // The median density of each bone segment: its typical voxel keeps the segment's hardness.
  std::vector<std::vector<uint32_t>> histograms(segments.size() + 1);
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (feelsDensity(segments[s].material)) histograms[s + 1].assign(kBins, 0);
  dispatchScalars(*anatomy.image, [&](const auto* hu) {
    for (std::size_t v = 0; v < n; ++v) {
      std::vector<uint32_t>& h = histograms[codes[v]];
      if (!h.empty()) ++h[std::size_t(binOf(double(hu[v])))];
    }
  });
  std::vector<double> typical(segments.size() + 1, 1.0);  // c(median HU) per code
  for (std::size_t code = 1; code < histograms.size(); ++code) {
    const std::vector<uint32_t>& h = histograms[code];
    if (h.empty()) continue;
    uint64_t total = 0;
    for (uint32_t c : h) total += c;
    uint64_t seen = 0;
    int bin = 0;
    while (bin < kBins - 1 && (seen += h[std::size_t(bin)]) * 2 < total) ++bin;
    typical[code] = densityHardness(double(bin + kLowestHu));
  }
  std::vector<uint8_t> scale(n, uint8_t(kDensityScaleOne));
  dispatchScalars(*anatomy.image, [&](const auto* hu) {
    for (std::size_t v = 0; v < n; ++v) {
      const uint8_t code = codes[v];
      if (histograms[code].empty()) continue;
      const double f = densityHardness(double(hu[v])) / typical[code] * kDensityScaleOne;
      scale[v] = uint8_t(std::clamp(std::lround(f), 1L, 255L));
    }
  });
  return scale;
}

}  // namespace fivrs::sim
