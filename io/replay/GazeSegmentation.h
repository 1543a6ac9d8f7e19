#pragma once
// Which segment each recorded gaze sample looked at, from the segmentation camera's frames in
// /vision_data/continuous_data/segm (one flat colour per segment, black where there is no
// surface; the head camera's view, which is the view Pupil's norm_pos is in).
//
// - colour -> segment: round(colour * 255) per channel of each row of /metadata/segments. A colour
//   that two segments share cannot say which of them was seen, and a black segment cannot be told
//   from "no surface": such colours map to no segment, with a note.
// - sample -> frame: the frame nearest in time (either side: a frame is a snapshot of a view that
//   moves continuously), within maxFrameDistanceS; a sample farther from every frame (the camera
//   was off, or frames were dropped) has no segment. Frames of every batch file count, so a sample
//   just after a rotation still finds the frame at the end of the previous file.
// - sample -> pixel: sim::gazePixel() (norm_pos is bottom-up, rows are stored top-down).
//
// Memory: only each file's `time` is read whole; a frame is read (one hyperslab row, one chunk)
// only when a sample needs it, into one reused buffer, and only its samples' pixels are looked
// up. A 20-minute session (12 000 frames of 640 x 480) costs one frame of memory.
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/recording/RecordingMetadata.h"
#include "sim/metrics/GazeAnalysis.h"

namespace fivrs::recording {

inline constexpr double kMaxGazeFrameDistanceS = 0.2;  // two frame periods at 10 Hz

// The colour the segmentation camera draws segment `colour` with, packed by sim::packRgb().
uint32_t segmentColourKey(const Color& colour);

struct SegmentColours {
  std::unordered_map<uint32_t, int> lookup;  // packed colour -> segment index (unambiguous ones)
  std::vector<std::string> notes;            // colours left out, and why
};
SegmentColours segmentColours(const std::vector<SegmentInfo>& segments);

struct GazeSegments {
  std::vector<int> segment;       // per gaze sample as given, -1: none
  std::size_t frames = 0;         // segmentation frames in the files
  std::size_t framesRead = 0;     // ... of them read because a sample needed them
  std::size_t withoutFrame = 0;   // samples farther than maxFrameDistanceS from every frame
  std::vector<std::string> notes; // for the metrics' gaze notes
};

// `files` are a session's batch files (Recording::files), `segments` its segment table, `gaze`
// its samples (any order). Files without /vision_data (no cameras, older recordings), with the
// segmentation camera off (empty segm) or left by a killed recorder are fine; what cannot be
// read is skipped with a note rather than thrown: the rest of the metrics do not depend on it.
GazeSegments segmentGaze(const std::vector<std::string>& files, const std::vector<SegmentInfo>& segments,
                         const std::vector<sim::GazeSample>& gaze,
                         double maxFrameDistanceS = kMaxGazeFrameDistanceS);

}  // namespace fivrs::recording
