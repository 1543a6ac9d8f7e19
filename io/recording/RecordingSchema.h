#pragma once
// The recording layout of INTERFACES.md ("Recording (HDF5), one session = one folder") in one
// place, so the writer, the reader and the tests cannot drift apart. Extensions beyond the FIVRS
// v3 layout are marked; readers that do not know them can ignore them.
#include <cstddef>
#include <string>

namespace fivrs::recording {

inline constexpr const char* kSchemaName = "fivrs-recording";
// Bumped whenever a name, a shape or a meaning changes; readers refuse versions they do not know.
inline constexpr int kSchemaVersion = 1;

// Groups (absolute paths).
inline constexpr const char* kMetadataGroup = "/metadata";
inline constexpr const char* kSegmentsDataset = "/metadata/segments";
inline constexpr const char* kRemovalsGroup = "/physics_data/intermittent_data/voxels_removed";
inline constexpr const char* kRestorationsGroup = "/physics_data/intermittent_data/voxels_restored";  // extension
inline constexpr const char* kBurrGroup = "/physics_data/intermittent_data/burr_change";
inline constexpr const char* kForceGroup = "/physics_data/intermittent_data/drill_force_feedback";
inline constexpr const char* kEventsGroup = "/physics_data/intermittent_data/events";
inline constexpr const char* kPosesGroup = "/physics_data/continuous_data/high_frequency_poses";
// Objects under kPosesGroup, each `<object>_pose` with time_stamp and pose (P,7).
inline constexpr const char* kDrillPose = "drill_pose";    // DrillState.goal (the device)
inline constexpr const char* kBurrPose = "burr_pose";      // DrillState.burr (the proxy)
inline constexpr const char* kCameraPose = "camera_pose";  // the session's view (head) camera, per frame
// Eye tracking (only in files of sessions with an eye tracker, GazeWriter.h).
inline constexpr const char* kGazeDataGroup = "/gaze_data";
inline constexpr const char* kGazeGroup = "/gaze_data/gaze";
inline constexpr const char* kPupilGroupPrefix = "/gaze_data/pupil_";  // + eye id
// Recording cameras (only in files of sessions that record them, VisionWriter.h): l_img, r_img,
// segm (N,H,W,3) uint8, depth (N,H,W) float32, time (N).
inline constexpr const char* kVisionGroup = "/vision_data/continuous_data";

// Fixed-length string columns. SWMR writing cannot safely append variable-length data (the
// global heap it lives in is outside SWMR's flush ordering), so event and burr strings are
// NUL-padded fixed-size fields; longer text is cut at a UTF-8 character boundary.
inline constexpr std::size_t kEventKindBytes = 32;
inline constexpr std::size_t kEventValueBytes = 64;
inline constexpr std::size_t kBurrTypeBytes = 16;

// File name of batch `index` of a session: "<session>_<NNNN>.h5".
std::string batchFileName(const std::string& sessionId, int index);

}  // namespace fivrs::recording
