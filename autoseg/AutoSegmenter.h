#pragma once
// Multi-atlas segmentation of a CT (issue 17): each atlas's synthetic intensity image
// (SyntheticIntensity.h) is put on the target by the best of the 48 axis orientations
// (OrientationSearch.h), registered rigid -> affine (ITK's registration v4) -> diffeomorphic demons on a
// coarse copy of both images, its labels carried to the target's full grid (nearest neighbour),
// and the atlases fused by majority vote (LabelFusion.h). No Qt, no widgets: fivrs-cli autoseg
// and the workstation share it.
#include <vector>

#include "AutosegTypes.h"

namespace fivrs::autoseg {

// Throws AutosegError on bad input: a target that is not 3-D or has no contrast, no atlas, an
// atlas without labels, an atlas that does not overlap the target.
Result segmentWithAtlases(const Volume& target, const std::vector<Atlas>& atlases, const Options& options = {});

}  // namespace fivrs::autoseg
