#pragma once
// Eye-tracking analysis of one session (plain C++, no widgets): fixations by dispersion (I-DT,
// Salvucci & Goldberg 2000), blinks from confidence drops, pupil diameter per eye, and dwell
// time per segment through a function that says which segment a gaze point looks at (a live
// session makes one from the segmentation camera's label images: LabelImageSegmentMap below; a
// recording from its recorded frames: io/replay/GazeSegmentation.h + sampleSegmentFunction).
//
// Definitions:
// - valid sample: confidence >= minConfidence. Only valid samples make fixations, dwell and
//   pupil means. Two valid samples more than maxGapS apart never belong to one fixation.
// - fixation (I-DT): the longest run of consecutive valid samples lasting at least
//   minFixationS whose dispersion (max x - min x) + (max y - min y) stays <= maxDispersion;
//   start = its first sample's time, duration = last - first, position = the samples' mean.
//   Dispersion is in normalized image units, or in degrees of visual angle (each coordinate
//   turned into an angle through a pinhole of the given field of view).
// - blink: confidence below blinkConfidence from a sample that follows a confident one until the
//   next confident sample; start = the first low sample, duration = the first confident
//   sample's time - start; kept when minBlinkS <= duration <= maxBlinkS and the tracker sent
//   samples throughout (no gap over maxGapS: a silent tracker is no blink).
// - dwell: each valid sample counts the time to the next sample (at most maxGapS) for the
//   segment it looks at; segments of one name are summed under that name.
// - fixation segment: the segment most of the fixation's samples look at (each sample at its own
//   time and position, as dwell counts them; "none" is a candidate too, so a fixation mostly on
//   the background has none); a tie goes to the one its samples reach first. Per sample rather
//   than the centroid, so that a fixation's segment is where most of its dwell went, and the
//   segment function is only ever asked about recorded samples (sampleSegmentFunction below).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/streams/GazeSample.h"

namespace fivrs::sim {

// The segment (index into the segment table) a gaze point looks at, or -1 for none.
using GazeSegmentFunction = std::function<int(double time, double normX, double normY)>;

struct GazeAnalysisOptions {
  double minConfidence = 0.6;  // Pupil Labs' usual threshold for usable data
  enum class DispersionUnit { Normalized, Degrees };
  DispersionUnit dispersionUnit = DispersionUnit::Normalized;
  double maxDispersion = 0.03;  // in dispersionUnit (0.03 of the view: ~2.5 degrees at 90 degrees)
  double fieldOfViewDeg[2] = {90.0, 90.0};  // horizontal, vertical; for DispersionUnit::Degrees
  double minFixationS = 0.1;
  double maxGapS = 0.1;
  double blinkConfidence = 0.5;
  double minBlinkS = 0.05, maxBlinkS = 0.5;
};

struct Fixation {
  double start = 0.0, duration = 0.0;  // s
  double x = 0.0, y = 0.0;             // mean norm_pos
  double dispersion = 0.0;             // in the options' unit
  std::size_t samples = 0;
  int segment = -1;                    // filled by analyseGaze when it can tell
  std::string segmentName;             // "" when none
};

struct Blink {
  double start = 0.0, duration = 0.0;
};

struct PupilSeries {
  int eye = 0;
  bool millimetres = false;  // diameters in mm (diameter_3d), else eye-image px
  std::vector<double> time, diameter;  // valid samples of that unit only
  double mean = 0.0;                   // NaN when there are none
};

struct GazeMetrics {
  std::size_t samples = 0;       // gaze samples
  std::size_t validSamples = 0;  // ... of them with confidence >= minConfidence
  std::size_t pupilSamples = 0;
  std::vector<Fixation> fixations;
  std::vector<Blink> blinks;
  std::vector<std::pair<std::string, double>> dwellS;  // segment name -> s, only segments looked at
  std::vector<PupilSeries> pupils;                      // by eye
  // What limits the segment figures (segment colours shared, gaze without segmentation frames...),
  // for the reader; copied from MetricsInput::gazeNotes.
  std::vector<std::string> notes;
  double meanFixationS() const;  // NaN without fixations
};

std::vector<Fixation> detectFixations(const std::vector<GazeSample>& gaze, const GazeAnalysisOptions& options = {});
std::vector<Blink> detectBlinks(const std::vector<GazeSample>& gaze, const GazeAnalysisOptions& options = {});
// Per eye (ascending): the valid samples in the eye's dominant unit (mm when it has any in mm).
std::vector<PupilSeries> pupilSeries(const std::vector<PupilSample>& pupil, const GazeAnalysisOptions& options = {});
// Seconds per segment index (size segmentCount).
std::vector<double> dwellPerSegment(const std::vector<GazeSample>& gaze, const GazeSegmentFunction& segmentAt,
                                    std::size_t segmentCount, const GazeAnalysisOptions& options = {});
// The segment of each fixation by the rule above; `gaze` as given to detectFixations.
void assignFixationSegments(std::vector<Fixation>& fixations, const std::vector<GazeSample>& gaze,
                            const GazeSegmentFunction& segmentAt, const std::vector<std::string>& segmentNames,
                            const GazeAnalysisOptions& options = {});
// Everything above. `segmentAt` may be empty (no segmentation camera): fixations then have no
// segment and dwellS is empty. Samples need not be sorted.
GazeMetrics analyseGaze(std::vector<GazeSample> gaze, const std::vector<PupilSample>& pupil,
                        const GazeSegmentFunction& segmentAt, const std::vector<std::string>& segmentNames,
                        const GazeAnalysisOptions& options = {});

// A label image of the scene as the segmentation camera saw it: one label per pixel, row-major,
// row 0 at the TOP (as images are stored). Labels are whatever the camera writes (segment label
// values, or colours packed by packRgb()).
struct LabelImage {
  int width = 0, height = 0;
  std::vector<uint32_t> labels;
};

inline uint32_t packRgb(uint8_t r, uint8_t g, uint8_t b) { return (uint32_t(r) << 16) | (uint32_t(g) << 8) | b; }

// The pixel a gaze point falls on in a width x height image stored top row first: norm_pos has
// its origin at the bottom left, so (col, row) = (floor(x * width), floor((1 - y) * height)),
// clamped to the image (x or y = 1 is the last column or row). False for points outside 0..1
// (gaze beyond the image), NaN, or an empty image.
bool gazePixel(double normX, double normY, int width, int height, int* col, int* row);

// A segment function that answers from a table: segment[k] for gaze[k] (the same time and
// position, exactly); any other point is none (-1). For data analysed after the fact (a
// recording), where every sample's segment is known beforehand; keeps its own copy.
GazeSegmentFunction sampleSegmentFunction(const std::vector<GazeSample>& gaze, const std::vector<int>& segment);

// Gaze -> segment through label images over time, pixel by gazePixel(); points outside the image
// and labels not in the lookup are "none" (-1).
class LabelImageSegmentMap {
 public:
  // label -> segment index
  explicit LabelImageSegmentMap(std::unordered_map<uint32_t, int> lookup);

  // Frames must come in time order; a gaze sample uses the newest frame at or before its time
  // (the first frame before that).
  void addFrame(double time, LabelImage image);
  // Drops frames older than the one that applies at `time` (a live session keeps few).
  void dropBefore(double time);
  std::size_t frameCount() const { return frames_.size(); }

  int segmentAt(double time, double normX, double normY) const;
  // A function sharing this map (which must outlive it).
  GazeSegmentFunction function() const;

 private:
  struct Frame {
    double time;
    LabelImage image;
  };
  std::unordered_map<uint32_t, int> lookup_;
  std::vector<Frame> frames_;
};

}  // namespace fivrs::sim
