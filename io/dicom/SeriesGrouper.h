#pragma once
// Splits scanned DICOM frames into candidate volumes, the way 3D Slicer and MITK do:
//
// 1. By SeriesInstanceUID.
// 2. Within a series, by what a single voxel grid cannot mix ("hard" keys): Rows/Columns,
//    BitsAllocated/PixelRepresentation, orientation (ImageOrientationPatient within 1e-3),
//    pixel spacing (within 0.1 %), and whether the frames carry a position at all. A series that
//    splits here gets `mixed-series` on every part and ids "<SeriesInstanceUID>#<n>". Parts that
//    are single slices next to other parts (localizers, radial sets) are rejected, as is a
//    series made only of single slices in different orientations.
// 3. Only where frames share a position: by echo, then temporal position, then acquisition
//    number ("soft" keys), taking the first key whose parts are free of repeated positions.
//    AcquisitionNumber is never split on otherwise: GE numbers each slice of one 2-D acquisition
//    differently (the MR series in shared/data), which must stay one volume.
//
// Colour images, objects without pixels (reports, presentation states) and images whose
// transfer syntax cannot be decoded are rejected with a reason; files of an otherwise loadable
// series that cannot be decoded are left out with `unsupported-transfer-syntax`.
#include <string>
#include <vector>

#include "DicomTypes.h"
#include "core/Dataset.h"
#include "io/common/LoadResult.h"

namespace fivrs::dicom {

struct FrameGroup {
  std::string seriesUid;
  std::string id;  // seriesUid, or seriesUid#n for parts of a split series
  std::vector<FrameRef> frames;
  bool positioned = false;  // every frame has ImagePositionPatient and ImageOrientationPatient
  std::vector<Warning> warnings;
};

struct Grouping {
  std::vector<FrameGroup> groups;
  std::vector<RejectedInput> rejected;
};

class SeriesGrouper {
 public:
  // `files` are headers read by DicomScanner; files with an error are ignored here.
  static Grouping group(const std::vector<DicomFile>& files);

  // Two positions closer than this along the slice normal are the same slice position (mm).
  static constexpr double kSamePositionMm = 0.01;
};

}  // namespace fivrs::dicom
