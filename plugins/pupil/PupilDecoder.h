#pragma once
// Turns Pupil Capture's messages (topic frame + msgpack dictionary) into samples on the session
// clock. Read fields:
//   gaze.*   norm_pos [x, y], confidence, timestamp, gaze_point_3d [x, y, z] (optional)
//   pupil.*  id (eye; else the digit after "pupil."), diameter (px), diameter_3d (mm, optional),
//            confidence, timestamp
// Unknown fields (base_data, ellipse, ...) are skipped.
//
// Pupil units: Pupil Capture publishes every eye frame twice when its 3D detector runs, as
// pupil.<eye>.2d (diameter in px) and pupil.<eye>.3d (also diameter_3d in mm), both with the
// frame's time stamp. One sample per frame and one unit per eye are kept: an eye that has sent a
// diameter_3d is in mm from then on and its 2D-only data are dropped; a 2D-only datum is held
// until the next datum of its eye shows whether a 3D one for the same frame follows.
#include <cstddef>
#include <string_view>

#include "sim/streams/GazeSample.h"

namespace fivrs::eyetracking::pupil {

class PupilDecoder {
 public:
  enum class Result { Gaze, Pupil, Held, Skipped, Invalid };

  // Decodes one message; samples (time = tracker time - offset) are appended to `out`.
  // Invalid: not msgpack, not a dictionary, required fields missing or not numbers.
  Result decode(std::string_view topic, const void* payload, std::size_t size, double offset, sim::GazeBatch& out);
  // Emits held 2D data (at a disconnect, or when the eye has sent nothing for a while).
  void flush(sim::GazeBatch& out);
  // Forgets the units learnt (a new connection may be another tracker setup).
  void reset();

  // What is known about one eye's data (PupilDecoder.cpp).
  struct Eye {
    bool millimetres = false;  // has sent diameter_3d
    bool held = false;         // `pending` waits for the next datum of this eye
    sim::PupilSample pending;
  };
  static constexpr int kEyes = 2;

 private:
  Eye eyes_[kEyes];
};

}  // namespace fivrs::eyetracking::pupil
