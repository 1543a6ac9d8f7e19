#pragma once
// Decodes the frames of one planned volume straight into its voxel buffer.
//
// Output type: the stored type (uint8, int16, uint16...) when no rescale applies; with a
// RescaleSlope/Intercept (warning `rescaled`, CT values become HU) int16 when all slopes and
// intercepts are whole numbers and the rescaled values fit int16, float32 otherwise.
// MONOCHROME1 values are kept as stored (warning `monochrome1`: low values display bright).
//
// Transfer syntaxes: native ones (implicit/explicit little, explicit big endian, deflated) are
// copied from the file frame by frame (DcmElement::getPartialValue, no whole-file buffer); RLE,
// JPEG (baseline, extended, lossless) and JPEG-LS go through DCMTK's codecs one frame at a time
// (DcmPixelData::getUncompressedFrame); JPEG 2000 (which DCMTK 3.6.7 cannot decode) through
// OpenJPEG (Jpeg2000Decoder). Files are decoded two at a time.
//
// Problems per slice never fail the volume: pixel data shorter than Rows x Columns x
// BitsAllocated (`truncated`) keeps the samples present and fills the rest, frames a codec
// rejects (`decode-failed`) and slices missing from the series are filled with the minimum
// of the decoded voxels. A volume is refused only when it does not fit in memory (MemAvailable,
// checked with io/common/MemoryGuard before allocating) or when no frame at all could be decoded.
#include <memory>
#include <string>
#include <vector>

#include "DicomTypes.h"
#include "SliceGeometry.h"
#include "core/Dataset.h"
#include "core/Volume.h"

namespace fivrs::dicom {

class PixelDecoder {
 public:
  // `frames` are the frames plan.slots index; the volume gets plan.geometry. Null with *error
  // ("<what>, <which file>, <what to do>") when no volume could be made.
  static std::shared_ptr<Volume> decode(const std::vector<DicomFile>& files,
                                        const std::vector<FrameRef>& frames,
                                        const SlicePlan& plan, int threads,
                                        std::vector<Warning>* warnings, std::string* error);
};

}  // namespace fivrs::dicom
