#pragma once
// The notifications of Pupil Capture's headset (HMD) calibration, as Pupil's HMD integrations
// (hmd-eyes) send them through Pupil Remote, and the results Pupil publishes:
//   start_plugin               {name: <plugin>, args: {}}       HMD_Calibration (2D) by default
//   calibration.should_start   {hmd_video_frame_size: [w, h], outlier_threshold: px}
//   calibration.add_ref_data   {ref_data: [{norm_pos: [x, y], mm_pos: [x, y, z], timestamp: <Pupil
//                               time>, id: <eye>}, ...]}   one entry per eye (0 and 1) per point,
//                               sent once per target
//   calibration.should_stop    {}
// Pupil then publishes notify.calibration.successful or notify.calibration.failed {reason} (the
// 2D plugin of Pupil 1.x reports only failures). Plain msgpack building and reading, no sockets.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "plugins/EyeTracker.h"

namespace fivrs::eyetracking::pupil {

struct PupilNotification {
  std::string subject;  // without "notify."
  std::string payload;  // msgpack dictionary, "subject" included (Pupil reads it from there)
};

// hmd-eyes' outlier threshold: 35 px of its 1000 px frame; scaled to the frame given.
double hmdOutlierThreshold(const CalibrationSetup& setup);

PupilNotification startPluginNotification(const std::string& plugin);
PupilNotification shouldStartNotification(const CalibrationSetup& setup);
// `pupilOffset` = Pupil time - session time: the time stamps go out in Pupil time.
PupilNotification referenceNotification(const std::vector<CalibrationReference>& references, double pupilOffset);
PupilNotification shouldStopNotification();

// A calibration result published by Pupil (the payload of a notify.calibration.* message).
struct CalibrationNotice {
  bool succeeded = false;
  std::string reason;  // of a failure, as Pupil words it
};
// nullopt for other subjects (started, stopped...) and for payloads that are not a dictionary.
std::optional<CalibrationNotice> readCalibrationNotice(const void* payload, std::size_t size);

}  // namespace fivrs::eyetracking::pupil
