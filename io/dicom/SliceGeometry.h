#pragma once
// Turns the frames of one candidate volume into a voxel grid: which frame goes into which slice,
// and what the grid is in LPS millimetres.
//
// Sorting and spacing. Slices are ordered by ImagePositionPatient projected on the slice normal
// (row direction x column direction of ImageOrientationPatient), never by InstanceNumber, and
// the slice step comes from those positions, never from SliceThickness/SpacingBetweenSlices.
// Origin = position of the first slice after sorting; direction columns = row direction, column
// direction, normal; dims [Columns, Rows, slices]; spacing [PixelSpacing[1], PixelSpacing[0],
// step].
//
// Policy for uneven positions (tolerances in mm along the normal):
// - duplicate-position: slices less than 0.01 mm apart are one position; the first (lowest
//   InstanceNumber) is kept, the others are left out.
// - missing-slices: a step that is n >= 2 times the local step (within 10 % of it) is a gap of
//   n-1 slices; the grid keeps them as slices filled with the volume's minimum, so every real
//   slice stays at its true position.
// - irregular-spacing: steps within 10 % of each other are regularized to their mean
//   ((last - first) / (slices - 1), so both end slices are exact) and warned about when a slice
//   then sits more than 0.01 mm (3D Slicer's default tolerance) from its recorded position. The
//   MR series in shared/data (steps 6.96..7.07 mm) loads with a 7.0005 mm step and this warning
//   (largest error 0.07 mm; dcm2niix's 7.0711 mm, its first step, would put the last slice
//   1.3 mm off). A step beyond 10 % that is no multiple ends a run: the frames are split into
//   volumes of regular spacing, each warned about; single slices left alone are rejected.
// - gantry-tilt: positions that move in-plane as the stack advances (a CT gantry tilted against
//   the table) are detected when the in-plane drift over the stack exceeds half a pixel; each
//   slice is then resampled (linear) onto the orthogonal grid, as dcm2niix does. This is
//   different from `oblique`, where the planes themselves are tilted against the LPS axes but the
//   stack advances along their normal (the MR series: 7.7 degrees oblique, no tilt).
// - oblique: a row or column direction more than 1e-3 (about 0.08 degrees) off every LPS axis.
//   The direction matrix keeps the true orientation; nothing is resampled.
// - no-geometry: frames without positions (a cine XA, a secondary capture) are stacked in file
//   order at 1 mm (or SpacingBetweenSlices) with the pixel spacing given or 1 mm.
#include <array>
#include <string>
#include <vector>

#include "DicomTypes.h"
#include "core/Dataset.h"
#include "core/ImageGeometry.h"

namespace fivrs::dicom {

struct SlicePlan {
  ImageGeometry geometry;
  // One entry per slice of the grid: index into the frames given to plan(), or -1 for a slice
  // missing from the series (filled).
  std::vector<int> slots;
  // Per slice: where the grid's (0, 0) pixel lies in the stored frame, in pixels (i, j). Empty
  // when no slice needs resampling (no gantry tilt).
  std::vector<std::array<double, 2>> shifts;
  std::vector<Warning> warnings;
};

struct SliceLayout {
  std::vector<SlicePlan> plans;          // usually one
  std::vector<std::string> leftAlone;    // why frames were dropped as single slices
  int leftAloneFrames = 0;
};

class SliceGeometry {
 public:
  static constexpr double kRegularTolerance = 0.10;   // of the step
  static constexpr double kPositionToleranceMm = 0.01;
  static constexpr double kObliqueTolerance = 1e-3;

  // `frames` all come from one FrameGroup; `files[i]` is the file of frames[i].
  static SliceLayout plan(const std::vector<const DicomFrame*>& frames,
                          const std::vector<const DicomFile*>& files, bool positioned);
};

}  // namespace fivrs::dicom
