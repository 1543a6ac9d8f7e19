#pragma once
// Paint and erase with a sphere brush: every voxel whose centre lies within diameter/2 mm of an
// LPS point is added to (paint) or removed from (erase) the segment. Distances are measured in
// patient mm through the grid's spacing and direction, so the brush stays round on anisotropic
// and oblique grids. A brush smaller than a voxel still hits the voxel under the point, as
// Slicer's paint effect does, so a click never does nothing inside the volume.
#include <vector>

#include "Effect.h"

namespace fivrs::editor {

enum class BrushMode { Paint, Erase };

class BrushEffect : public Effect {
 public:
  // One stroke: the sphere at each point (a drag gives several). std::invalid_argument when the
  // diameter is not > 0.
  BrushEffect(BrushMode mode, std::vector<Vec3> pointsLps, double diameterMm);
  std::string describe() const override;
  EffectResult apply(const EffectInput& input, const Progress& progress) const override;

 private:
  BrushMode mode_;
  std::vector<Vec3> points_;
  double diameter_;
};

// The voxels of one sphere on `g` (what a stroke point sets), for previews and tests.
BinaryMask sphereMask(const ImageGeometry& g, const Vec3& centreLps, double diameterMm);

}  // namespace fivrs::editor
