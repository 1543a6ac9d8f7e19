#pragma once
// What the DICOM reader keeps of a file after reading its header: enough to group, sort and
// decode it without parsing it again for anything but its pixels. Plain C++ (no DCMTK types), so
// the scanner, grouper, geometry and decoder stages can be tested and reasoned about alone.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/ImageGeometry.h"

class DcmFileFormat;

namespace fivrs::dicom {

// One 2-D image: a single-frame file, or one frame of a multi-frame file. Geometry comes from
// the top-level attributes or, for enhanced multi-frame objects, from the functional groups.
struct DicomFrame {
  int frameIndex = 0;  // 0-based frame number inside its file
  bool hasPosition = false;
  Vec3 position{0, 0, 0};  // ImagePositionPatient: centre of the first transmitted pixel, LPS mm
  bool hasOrientation = false;
  std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};  // ImageOrientationPatient: row, column
  bool hasPixelSpacing = false;
  std::array<double, 2> pixelSpacing{1, 1};  // DICOM order: [between rows, between columns]
  double sliceThickness = 0;                  // only for single-slice volumes (no positions)
  double rescaleSlope = 1;
  double rescaleIntercept = 0;
  // Keys that separate images sharing a position (multi-echo, dynamic, repeated acquisitions).
  std::string echoKey, temporalKey, acquisitionKey;
  int instanceNumber = 0;  // tie-breaker only: slices are never ordered by it when positioned
};

// One DICOM file after its header was read.
struct DicomFile {
  std::string path;
  std::string error;  // not empty: the file could not be read as DICOM (why)
  bool notDicom = false;  // with error: the bytes are not DICOM at all (a stray file in a folder)
  bool isDicomDir = false;
  // Not empty: a valid DICOM object that is not an image (a report, a presentation state...):
  // what it is. Such files are listed as rejected, not as errors.
  std::string notAnImage;

  std::string sopClassUid, sopInstanceUid, seriesUid, studyUid, frameOfReferenceUid;
  std::string modality, seriesDescription, seriesNumber, studyDescription, studyDate;
  std::string imageType;
  // For the DICOM browser only (who the images belong to). They never reach a Dataset.
  std::string patientName, patientId;
  std::string rescaleType;
  std::string characterSet;  // SpecificCharacterSet, to turn descriptions into UTF-8

  std::string transferSyntaxUid;
  int transferSyntax = 0;  // DCMTK E_TransferSyntax, kept as int to keep DCMTK out of headers
  std::string transferSyntaxProblem;  // not empty: the pixels cannot be decoded (why)
  bool encapsulated = false;

  bool hasPixelData = false;
  unsigned long long pixelDataLength = 0;  // native pixel data: bytes the element declares
  int rows = 0, columns = 0, samplesPerPixel = 1, bitsAllocated = 0, bitsStored = 0,
      highBit = 0, pixelRepresentation = 0, planarConfiguration = 0;
  std::string photometric;
  // Frames this file provides: NumberOfFrames, bounded by the frames its pixel data can hold
  // (DicomScanner::readHeader), so nothing is ever allocated for frames that are not there.
  int numberOfFrames = 1;
  // Not empty: NumberOfFrames claimed more frames than the pixel data holds (what and how many
  // were kept); the grouper turns it into a `truncated` warning of the volume.
  std::string framesProblem;
  bool enhanced = false;  // geometry came from functional groups
  // Classic multi-frame stacks (NM, some US) give one position for the first frame and a
  // slice spacing instead of per-frame positions.
  double spacingBetweenSlices = 0;
  bool hasFirstFramePosition = false;
  Vec3 firstFramePosition{0, 0, 0};
  std::vector<DicomFrame> frames;
  // The parsed header (pixels left in the file), kept when the scan was asked to, so that the
  // decoder does not parse the file a second time. Null otherwise.
  std::shared_ptr<DcmFileFormat> dataset;

  bool ok() const { return error.empty(); }
  std::size_t frameBytes() const {
    return static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns) *
           static_cast<std::size_t>(samplesPerPixel) *
           static_cast<std::size_t>((bitsAllocated + 7) / 8);
  }
};

// A frame of a scanned file, by index into the scan result.
struct FrameRef {
  int file = 0;
  int frame = 0;
};

}  // namespace fivrs::dicom
