#pragma once
// What every batch file of a recording says about itself (/metadata): who (a pseudonym), on what
// anatomy (a file or demo name plus its SHA-256, never a patient name or any DICOM patient field),
// on which grid, with which segments, by which software.
#include <cstdint>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "core/ImageGeometry.h"
#include "core/Segment.h"

namespace fivrs::recording {

// One row of /metadata/segments.
struct SegmentInfo {
  int32_t labelValue = 0;
  int32_t layer = 0;
  std::string name;
  Color colour;
  bool critical = false;
  bool operator==(const SegmentInfo& o) const {
    return labelValue == o.labelValue && layer == o.layer && name == o.name && colour == o.colour &&
           critical == o.critical;
  }
};

struct RecordingMetadata {
  std::string sessionId;                  // chosen by the recorder when empty
  std::string participant = "anonymous";  // a pseudonym given by the study, never a real name
  std::string anatomy;                    // file name or demo name
  std::string anatomySha256;
  ImageGeometry geometry;
  std::vector<SegmentInfo> segments;      // in the segment table's order (segmentIndex)
  std::string softwareVersion = defaultSoftwareVersion();
  double batchSeconds = 30.0;             // written from RecorderOptions::batchSeconds
  // Filled by the reader: the first file's values.
  int schemaVersion = 0;
  std::string createdUtc;

  // From a loaded data set and the SHA-256 the caller computed for it. Only the grid, the segment
  // table and a name that cannot be a patient's are taken (see anatomyName()).
  static RecordingMetadata fromDataset(const Dataset& dataset, const std::string& anatomySha256,
                                       const std::string& participant = "anonymous");
  // The `anatomy` value for a data set: the demo's id, the file name of a file, and for DICOM
  // (whose folder names and descriptions often carry the patient's name) "dicom-series-" plus the
  // first 12 digits of the hash.
  static std::string anatomyName(const Dataset& dataset, const std::string& anatomySha256);
  static std::string defaultSoftwareVersion();

  // Name of segment `index` of the table, "" when out of range (-1: unlabelled material).
  std::string segmentName(int32_t index) const;
  // Index of the segment with this layer and label value, -1 when there is none.
  int32_t findSegment(int32_t layer, int32_t labelValue) const;
};

}  // namespace fivrs::recording
