#pragma once
// An intensity image for an atlas that is only a label map: each segment gets the Hounsfield
// value a CT shows for its tissue, so a label-only anatomy (FIVRS's PNG stacks) can be registered
// to a CT by intensity.
//
// The table (HU): air -1000, bone 1500, fluid 10, soft tissue 40, vessel 50. The tissue of a
// segment comes from its name (imagingTissueForName): core/Segment.h's materials describe how the
// drill meets a structure (a labyrinth segment is "otic capsule" there), not what a CT shows
// (the FIVRS "Bony_Labyrinth" label is the fluid-filled lumen), so autoseg keeps its own small
// name rule. Label 0 is air: in the FIVRS stacks it is "Empty/air" (the region outside the
// segmented temporal bone was removed), which is what their CT-like targets show too.
#include <string>

#include "core/Segmentation.h"

namespace fivrs::autoseg {

enum class ImagingTissue { Air, Bone, Fluid, SoftTissue, Vessel };

// Hounsfield units of the table above.
double hounsfield(ImagingTissue tissue);
// By whole words of the name, case-insensitive: "Empty/air", "EAC", "Mastoid air" are air; bone
// and the ossicles are bone; labyrinth, cochlea, aqueducts, IAC are fluid; nerves and the chorda
// are soft tissue; ICA, carotid, sinus, dura, jugular, vein, artery are vessel; anything else is
// soft tissue.
ImagingTissue imagingTissueForName(const std::string& segmentName);

// A float32 volume on the segmentation's grid: each voxel the HU of the segment its label belongs
// to (later layers win where segments overlap), label 0 and unnamed labels air.
Volume synthesizeIntensity(const Segmentation& labels);

}  // namespace fivrs::autoseg
