#pragma once
// Bone that feels like its CT. Where a CT in Hounsfield units lies under the segmentation (a CT
// segmented in the editor or by autoseg, a plain CT drilled by its densities, the demo), each
// voxel of a bone or otic-capsule segment gets a hardness that follows its own density: a
// cortical shell is harder than the trabecular bone behind it, and a mastoid air cell inside a
// segment labelled bone gives way, so the burr breaks through with a drop in force. Soft
// tissues, nerves and vessels keep their segment's hardness: HU cannot tell a nerve from the
// tissue around it, and the critical structures must feel the same on any scan.
//
// The curve (relative hardness by density, linear between the points, flat beyond the ends):
//     HU      -1000  -400    0    300   800   1200  1600  2000
//     c(HU)    0.03  0.06  0.15  0.40  0.70  1.00  1.20  1.40
// (air and air cells, fat and marrow, trabecular bone 300..800 HU, cortical bone 800..1600 HU,
// the otic capsule near 2000 HU: clinical temporal-bone CT ranges; at 800, 1200 and 2000 HU it
// gives the CT material classes' hardness, CtMaterials.h). A voxel's hardness is its segment's
// hardness times c(HU) / c(median HU of the segment): the segment's typical voxel keeps the
// hardness the Segments panel shows, while density spreads it, and a scanner whose calibration
// is off by some HU changes nothing. The factor is kept within [1/64, 255/64].
#include <cstdint>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "MaterialGrid.h"

namespace fivrs::sim {

struct DensityPoint {
  double hu;
  double hardness;
};

// The curve above, ascending in HU.
const std::vector<DensityPoint>& densityHardnessCurve();
// c(HU): linear between the curve's points, the end values beyond them.
double densityHardness(double hu);

// A density as a user reads it: whole HU.
std::string huText(double hu);

// "" when the dataset's image holds a CT's Hounsfield units on the segmentation's grid (modality
// CT, or a signed image whose values reach down to air when the file does not say); otherwise
// what it is instead (MR, 8-bit values, the label map itself, ...), for a user to read.
std::string hounsfieldProblem(const Dataset& dataset);

// The factor on each voxel's segment hardness, in 1/kDensityScaleOne, for the grid built from
// `anatomy`: empty when the anatomy has no CT under it (hounsfieldProblem) or no bone segment.
// Voxels outside bone segments hold kDensityScaleOne.
constexpr int kDensityScaleOne = 64;
std::vector<uint8_t> densityHardnessScale(const Dataset& anatomy, const MaterialGrid& grid);

}  // namespace fivrs::sim
