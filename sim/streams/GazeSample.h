#pragma once
// Eye-tracker samples as the session, the recorder and the analysis see them: plain structs on
// the session clock (seconds since the session start, the clock of every recorded group), so the
// recorder and the metrics need nothing from plugins/ (which produces them).
#include <cmath>
#include <vector>

namespace fivrs::sim {

// One gaze point. normX/normY are Pupil's norm_pos: the position in the scene (world) image,
// 0..1, origin at the BOTTOM-left corner, y up. Values outside 0..1 are gaze beyond the image.
struct GazeSample {
  double time = 0.0;        // session clock, s
  double normX = 0.0, normY = 0.0;
  double confidence = 0.0;  // 0..1 (Pupil's detection confidence)
  bool has3d = false;       // point3d holds gaze_point_3d
  double point3d[3] = {NAN, NAN, NAN};  // Pupil's gaze_point_3d (world camera frame, mm)
};

// One pupil measurement of one eye. `diameter` is Pupil's `diameter_3d` in millimetres when the
// tracker sends it (its 3D eye model is fitted), else its 2D `diameter` in eye-image pixels;
// `millimetres` says which. The Pupil client keeps one unit per eye (PupilTracker.h).
struct PupilSample {
  double time = 0.0;        // session clock, s
  int eye = 0;              // 0 right, 1 left (Pupil's eye ids)
  double diameter = 0.0;    // mm when millimetres, else px
  bool millimetres = false;
  double confidence = 0.0;  // 0..1
};

// What a tracker hands out in one go, oldest first.
struct GazeBatch {
  std::vector<GazeSample> gaze;
  std::vector<PupilSample> pupil;
  bool empty() const { return gaze.empty() && pupil.empty(); }
  void clear() {
    gaze.clear();
    pupil.clear();
  }
};

}  // namespace fivrs::sim
