#pragma once
// The removed-volume view (the FIVRS paper's figure of what a session drilled): the voxels a
// session removed, coloured by the segment they belonged to, over a faint intact anatomy. Built
// as an ordinary labelled data set, so the 3D view, `fivrs-cli render --removed` and the session
// report draw it with the renderer they already have.
//
// Labels of the result (one layer):
//   - removed voxels of each segment, opaque, in the segment's colour; removed voxels of a
//     critical segment (a violation) in `violationColor`, so they stand out at any size;
//   - intact voxels of each critical segment in its own colour, half transparent: where the
//     nerve or the sinus lies relative to the cavity;
//   - every other intact voxel in one faint grey label ("Intact anatomy").
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "Dataset.h"

namespace fivrs {

struct RemovedVolumeStyle {
  double intactOpacity = 0.06;
  double intactCriticalOpacity = 0.3;
  Color intactColor{0.75, 0.75, 0.75};
  Color violationColor{1.0, 0.1, 0.1};
};

// `removed`: one byte per voxel of the anatomy's grid, non-zero where drilled away (as
// recording::removedMaskAt gives it). Throws std::invalid_argument when the anatomy has no
// segments, or more segments than one 8-bit layer can label twice (over 126 critical ones).
std::shared_ptr<Dataset> removedVolumeView(const Dataset& anatomy, const std::vector<uint8_t>& removed,
                                           const RemovedVolumeStyle& style = {});

// The index box of the removed voxels (empty when nothing was removed): where a picture of the
// removed volume should look.
VoxelBox removedExtent(const std::vector<uint8_t>& removed, const ImageGeometry& geometry);

}  // namespace fivrs
