#include "AutoSegmenter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "AtlasFrame.h"
#include "ItkImages.h"
#include "LabelFusion.h"
#include "LabelTable.h"
#include "Registration.h"
#include "SideFinder.h"
#include "SyntheticIntensity.h"

namespace fivrs::autoseg {

namespace {

using Clock = std::chrono::steady_clock;
using itkimg::FloatImage;
using itkimg::LabelImage;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void checkTarget(const Volume& target) {
  const auto& d = target.geometry().dims;
  if (d[0] < 8 || d[1] < 8 || d[2] < 8)
    throw AutosegError("the target is " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]) +
                       " voxels: atlas segmentation needs a 3-D image (at least 8 voxels along each axis); "
                       "load the whole CT series, not one slice");
  const auto range = target.range();
  if (range.second - range.first < 1e-6)
    throw AutosegError("the target has one value everywhere (" + fixed(range.first, 1) + "): no contrast to register to");
}

// Coarse voxel sizes: about 80 voxels along the longest side for registration, 32 for the
// orientation search; never finer than the target itself.
struct Resolutions {
  double registration, search;
};
Resolutions resolutionsFor(const FloatImage* target) {
  const double finest = itkimg::finestSpacing(target);
  const double side = itkimg::longestSideMm(target);
  return {std::max(finest, side / 80.0), std::max(finest, side / 32.0)};
}

// The target and one atlas at the two coarse levels.
struct Pyramid {
  FloatImage::Pointer registration, search;
};
Pyramid pyramid(FloatImage* full, const Resolutions& r) {
  Pyramid p;
  p.registration = itkimg::downsample(full, r.registration);
  p.search = itkimg::downsample(p.registration, r.search);  // from the smaller copy: one pass less over the full grid
  return p;
}

struct Placement {
  AxisOrientation orientation;
  itk::Point<double, 3> atlasCentre, targetCentre;  // equal to each other without the search
};

// The best axis orientation: all 48 ranked by correlation at the search level, the three best
// refined by a short rigid registration there, the best correlation after it wins (the coarse
// ranking alone confuses near-symmetric orientations).
Placement placeAtlas(const Pyramid& target, const Pyramid& atlas, const Options& options, const std::string& name) {
  Placement p;
  if (!options.searchOrientation) {
    auto moved = itkimg::warpIntensity(atlas.search, itkimg::CompositeTransform::New(), target.search);
    const float* v = moved->GetBufferPointer();
    const std::size_t n = moved->GetLargestPossibleRegion().GetNumberOfPixels();
    if (std::none_of(v, v + n, [](float x) { return x > -500.0f; }))
      throw AutosegError("atlas '" + name + "' does not overlap the target where their geometries put them; "
                         "let the orientation search place it (drop the option that turns it off)");
    return p;  // identity, centres at the origin
  }
  p.targetCentre = itkimg::centreAbove(target.search, -500.0f, "the target");
  p.atlasCentre = itkimg::centreAbove(atlas.search, -500.0f, "atlas '" + name + "'");
  const auto ranked = itkimg::rankOrientations(target.search, atlas.search, p.targetCentre, p.atlasCentre);
  itkimg::RegistrationPlan quick;
  quick.affine = quick.deformable = false;
  quick.rigidIterations = 40;
  quick.samplingFraction = 0.5;
  double best = -2;
  for (std::size_t c = 0; c < std::min<std::size_t>(3, ranked.size()); ++c) {
    auto moved = itkimg::reframed<FloatImage>(atlas.search, ranked[c].orientation, p.atlasCentre, p.targetCentre);
    auto t = itkimg::registerAtlas(target.search, moved, quick, name);
    const double r = itkimg::correlation(target.search, itkimg::warpIntensity(moved, t, target.search));
    if (options.log)
      options.log("  orientation " + ranked[c].orientation.describe() + (ranked[c].orientation.mirrored() ? " (mirrored)" : "") +
                  ": correlation " + fixed(ranked[c].correlation, 3) + " coarse, " + fixed(r, 3) + " after rigid");
    if (r > best) {
      best = r;
      p.orientation = ranked[c].orientation;
    }
  }
  return p;
}

// An atlas's unified labels as a Segmentation with the unified table (names decide the tissue).
Segmentation unifiedSegmentation(Volume labels, const LabelTable& table) {
  Segmentation s(labels.geometry(), 0);
  s.addLayer(std::make_shared<Volume>(std::move(labels)));
  s.segments() = table.segments();
  return s;
}

}  // namespace

Result segmentWithAtlases(const Volume& target, const std::vector<Atlas>& atlases, const Options& options) {
  const auto t0 = Clock::now();
  auto log = [&](const std::string& line) {
    if (options.log) options.log(line);
  };
  checkTarget(target);
  if (atlases.empty()) throw AutosegError("no atlas given: name at least one labelled case with --atlas");
  LabelTable table;
  for (const Atlas& a : atlases) {
    if (!a.labels) throw AutosegError("atlas '" + a.name + "' has no segmentation: an atlas must be a labelled case");
    table.add(a.name, *a.labels);
  }
  const int labelCount = static_cast<int>(table.segments().size());

  auto targetFull = itkimg::toFloatImage(target);
  const Resolutions res = resolutionsFor(targetFull);
  const Pyramid targetLevels = pyramid(targetFull, res);
  log("target " + std::to_string(target.geometry().dims[0]) + "x" + std::to_string(target.geometry().dims[1]) + "x" +
      std::to_string(target.geometry().dims[2]) + ", registration at " + fixed(res.registration, 2) + " mm, search at " +
      fixed(res.search, 2) + " mm");

  Result result;
  std::vector<Volume> carried;
  std::vector<double> weights;
  for (std::size_t i = 0; i < atlases.size(); ++i) {
    const auto ta = Clock::now();
    const Atlas& atlas = atlases[i];
    const std::string tag = "atlas " + std::to_string(i + 1) + "/" + std::to_string(atlases.size()) + " " + atlas.name;
    Segmentation unified = unifiedSegmentation(table.unifiedLabels(i, atlas.name, *atlas.labels), table);
    auto atlasFull = itkimg::toFloatImage(synthesizeIntensity(unified));
    const Pyramid atlasLevels = pyramid(atlasFull, res);
    atlasFull = nullptr;

    const Placement place = placeAtlas(targetLevels, atlasLevels, options, atlas.name);
    log(tag + ": orientation " + place.orientation.describe() + (place.orientation.mirrored() ? " (mirrored)" : "") + ", " +
        fixed(secondsSince(ta), 1) + " s");
    auto moving = itkimg::reframed<FloatImage>(atlasLevels.registration, place.orientation, place.atlasCentre, place.targetCentre);
    itkimg::RegistrationPlan plan;
    plan.deformable = options.deformable;
    plan.log = options.log;
    auto transform = itkimg::registerAtlas(targetLevels.registration, moving, plan, atlas.name);
    const double r = itkimg::correlation(targetLevels.registration, itkimg::warpIntensity(moving, transform, targetLevels.registration));
    log(tag + ": registered, correlation " + fixed(r, 3) + ", " + fixed(secondsSince(ta), 1) + " s");

    auto labels = itkimg::toLabelImage(unified.layer(0));
    auto placedLabels = itkimg::reframed<LabelImage>(labels, place.orientation, place.atlasCentre, place.targetCentre);
    auto warped = itkimg::warpLabels(placedLabels, transform, targetFull);
    Volume v(target.geometry(), ScalarType::UInt8);
    std::copy_n(warped->GetBufferPointer(), v.voxelCount(), v.data<uint8_t>());
    if (std::all_of(v.bytes().begin(), v.bytes().end(), [](uint8_t x) { return x == 0; }))
      throw AutosegError("atlas '" + atlas.name + "' carries no label into the target after registration: they do not overlap; "
                         "check that the atlas shows the same region as the target");
    carried.push_back(std::move(v));
    // A poor match still votes, but loses the ties.
    weights.push_back(std::max(r, 0.01));
    result.atlases.push_back({atlas.name, place.orientation.mirrored(), place.orientation.describe(), r, secondsSince(ta)});
    log(tag + ": labels carried, " + fixed(secondsSince(ta), 1) + " s");
  }

  std::vector<const Volume*> votes;
  for (const Volume& v : carried) votes.push_back(&v);
  FusedLabels fused = fuseByMajorityVote(votes, weights, labelCount);
  carried.clear();

  result.segmentation = Segmentation(target.geometry(), 0);
  result.segmentation.addLayer(std::make_shared<Volume>(std::move(fused.labels)));
  result.segmentation.segments() = table.segments();
  for (const Segment& s : table.segments())
    result.structures.push_back({s.name, fused.voxels[static_cast<std::size_t>(s.labelValue)],
                                 fused.confidence[static_cast<std::size_t>(s.labelValue)]});
  result.side = options.side ? *options.side : findSide(result.segmentation);
  result.seconds = secondsSince(t0);
  log("fused " + std::to_string(atlases.size()) + " atlas(es), side " + sideName(result.side) + ", " + fixed(result.seconds, 1) + " s");
  return result;
}

}  // namespace fivrs::autoseg
