#pragma once
// What a DICOM SEG file holds, read and bounded before anything is placed on a grid: its
// segments, and per frame the plane it lies in, the segment it belongs to and its mask. Every
// count comes from what the file actually carries (frames the pixel data can hold, segment
// numbers that exist), so a lying header yields an error or fewer frames, never a crash.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/Dataset.h"
#include "core/ImageGeometry.h"
#include "SegTerminology.h"
#include "core/Segment.h"

namespace fivrs::dicomseg {

struct SegFrame {
  int segment = 0;  // index into SegFrameTable::segments
  Vec3 position{0, 0, 0};
  std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};  // row direction, column direction
  std::array<double, 2> pixelSpacing{1, 1};             // DICOM order: between rows, columns
  std::vector<std::uint8_t> mask;                       // rows x columns, 1 inside
};

struct SegFrameTable {
  std::string seriesUid, studyUid, frameOfReferenceUid, seriesDescription;
  std::vector<std::string> referencedSeriesUids;  // ReferencedSeriesSequence
  int rows = 0, columns = 0;
  std::vector<Segment> segments;  // name, colour (CIELab -> RGB); layer/label set later
  std::vector<SegTerms> terms;    // per segment: its category and type codes
  std::vector<SegFrame> frames;
  std::vector<Warning> warnings;
};

// Whether the file's SOP class is Segmentation Storage (reads only the start of the file).
bool isDicomSegFile(const std::string& path);

// False with *error ("cannot read DICOM SEG '<path>': <what>") for anything that is not a
// readable SEG.
bool readSegFrameTable(const std::string& path, SegFrameTable* table, std::string* error);

}  // namespace fivrs::dicomseg
