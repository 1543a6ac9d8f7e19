#pragma once
// Between a segment (a label value on one layer of a core::Segmentation) and its BinaryMask.
//
// Writing a mask back follows 3D Slicer's Segment Editor masking rule "Modify other segments":
//   Overwrite all   the edited segment takes every voxel of its new mask; where another segment
//                   had one of them (on any layer) that segment loses it
//   Overwrite none  the edited segment takes only the new voxels no other segment holds
// Voxels leaving the mask are cleared on the segment's layer only. Labels that belong to no
// segment in the table are free space. The layers stay valid: one label per voxel per layer,
// labels 1..255, no segment ever moved to another layer.
#include <cstdint>
#include <string>
#include <vector>

#include "BinaryMask.h"
#include "core/Segmentation.h"

namespace fivrs::editor {

enum class OverwriteMode { All, None };

// The voxels of one layer in a box, before and after an edit (what undo keeps).
struct LayerPatch {
  int layer = 0;
  VoxelBox box;
  std::vector<uint8_t> before, after;  // box voxels, i fastest
  std::size_t bytes() const { return before.size() + after.size(); }
};

// The mask of segments()[index].
BinaryMask segmentMask(const Segmentation& segmentation, int index);

// Writes `mask` as segments()[index] with the masking rule and returns what changed, one patch
// per layer that changed, each over the box of voxels that changed on it.
std::vector<LayerPatch> writeSegmentMask(Segmentation& segmentation, int index, const BinaryMask& mask,
                                         OverwriteMode mode);

// Copies a patch's before (undo) or after (redo) voxels into its layer.
void applyPatch(Segmentation& segmentation, const LayerPatch& patch, bool after);

// The voxels of a layer in a box (i fastest).
std::vector<uint8_t> readBox(const Volume& layer, const VoxelBox& box);

}  // namespace fivrs::editor
