#pragma once
// The atlases' labels on the target, fused into one label map: majority voting (ITK's
// LabelVotingImageFilter); a voxel where two or more labels tie for the most votes goes to the
// label whose voters weigh most (each atlas's weight is how well it matched the target), so two
// atlases that disagree do not leave holes. Each structure's confidence is the agreement between
// the atlases over its fused voxels.
#include <vector>

#include "core/Volume.h"

namespace fivrs::autoseg {

struct FusedLabels {
  Volume labels;                   // uint8 on the votes' grid
  std::vector<std::size_t> voxels;  // per label value 0..labelCount
  // Per label value: mean over its fused voxels of (atlases voting for it) / (atlases); 0 where
  // the label has no voxel.
  std::vector<double> confidence;
};

// votes: uint8 label maps on one grid (values 0..labelCount, labelCount <= 254); weights: one
// per map, > 0. Throws AutosegError on an empty list, grids that differ, or a bad weight count.
FusedLabels fuseByMajorityVote(const std::vector<const Volume*>& votes, const std::vector<double>& weights, int labelCount);

}  // namespace fivrs::autoseg
