#pragma once
// Geometry of enhanced multi-frame objects (Enhanced CT/MR/PET, and the legacy-converted
// enhanced classes): each frame's position, orientation, pixel spacing and rescale live in
// functional groups, not at the top level. The Shared group gives the defaults, the item of
// PerFrameFunctionalGroupsSequence for a frame overrides them (PS3.3 C.7.6.16).
#include <string>

#include "DicomTypes.h"

class DcmItem;

namespace fivrs::dicom {

class EnhancedMultiframe {
 public:
  // Whether the data set describes its frames with functional groups.
  static bool isEnhanced(DcmItem& dataset);

  // Fills file->frames, one entry per frame present (file->numberOfFrames, already bounded by
  // the pixel data); the per-frame groups must match `claimedFrames` (NumberOfFrames). Reads
  // PlanePositionSequence, PlaneOrientationSequence, PixelMeasuresSequence,
  // PixelValueTransformationSequence, FrameContentSequence (stack, in-stack position, temporal
  // index) and MREchoSequence. Returns false with *why when the groups contradict the frame
  // count.
  static bool readFrames(DcmItem& dataset, int claimedFrames, DicomFile* file, std::string* why);
};

}  // namespace fivrs::dicom
