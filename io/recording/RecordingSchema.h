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
// Burr surface to each critical segment at the pose rate (CriticalDistanceWriter.h).
inline constexpr const char* kCriticalDistanceGroup = "/physics_data/continuous_data/critical_distance";
inline constexpr const char* kCriticalDistanceSegmentsAttribute = "segments";
// Heat at the pose rate (TemperatureWriter.h); the same `segments` attribute.
inline constexpr const char* kTemperatureGroup = "/physics_data/continuous_data/temperature";
// Eye tracking (only in files of sessions with an eye tracker, GazeWriter.h).
inline constexpr const char* kGazeDataGroup = "/gaze_data";
inline constexpr const char* kGazeGroup = "/gaze_data/gaze";
inline constexpr const char* kPupilGroupPrefix = "/gaze_data/pupil_";  // + eye id
// Recording cameras (only in files of sessions that record them, VisionWriter.h): l_img, r_img,
// segm (N,H,W,3) uint8, depth (N,H,W) float32, time (N).
inline constexpr const char* kVisionGroup = "/vision_data/continuous_data";
// FIVRS v3 metadata (MetadataV3.h): datasets camera_intrinsic, camera_extrinsic, baseline,
// voxel_volume (attribute units), README.
inline constexpr const char* kMetadataV3Group = "/metadata_v3";
namespace v3 {
inline constexpr const char* kCameraIntrinsic = "camera_intrinsic";
inline constexpr const char* kCameraExtrinsic = "camera_extrinsic";
inline constexpr const char* kBaseline = "baseline";
inline constexpr const char* kVoxelVolume = "voxel_volume";
inline constexpr const char* kReadme = "README";
}  // namespace v3

// Dataset (column) names inside the groups above: the writers create them, the readers open them
// by these names and nothing else.
namespace column {
inline constexpr const char* kTimeStamp = "time_stamp";  // every group's time, s on the session clock
inline constexpr const char* kVoxelRemoved = "voxel_removed";  // (N,3) i,j,k of the anatomy grid
inline constexpr const char* kVoxelRestored = "voxel_restored";  // (N,3), extension
inline constexpr const char* kVoxelLabel = "voxel_label";
inline constexpr const char* kVoxelColor = "voxel_color";  // (N,4) uint8 RGBA of the segment
inline constexpr const char* kVoxelLayer = "voxel_layer";
inline constexpr const char* kVoxelTimeStamp = "voxel_time_stamp";
inline constexpr const char* kEventIndex = "event_index";
inline constexpr const char* kRemovalsBefore = "removals_before";
inline constexpr const char* kBurrSize = "burr_size";
inline constexpr const char* kBurrType = "burr_type";
inline constexpr const char* kWrench = "wrench";  // (N,6) force and torque
inline constexpr const char* kKind = "kind";
inline constexpr const char* kValue = "value";
inline constexpr const char* kValueNumber = "value_number";
inline constexpr const char* kPose = "pose";  // (N,7) x, y, z, qx, qy, qz, qw
inline constexpr const char* kDistanceMm = "distance_mm";  // critical_distance: (N,S) float32
inline constexpr const char* kBurrC = "burr_c";            // temperature: (N,) float32, °C at the burr
inline constexpr const char* kStructureC = "structure_c";  // temperature: (N,S) float32, °C per structure
inline constexpr const char* kIrrigation = "irrigation";   // temperature: (N,) uint8, 1 while irrigating
inline constexpr const char* kNormPos = "norm_pos";
inline constexpr const char* kConfidence = "confidence";
inline constexpr const char* kGazePoint3d = "gaze_point_3d";
inline constexpr const char* kDiameter = "diameter";
inline constexpr const char* kDiameterIsMm = "diameter_is_mm";
inline constexpr const char* kLeftImage = "l_img";  // vision: (N,H,W,3) uint8
inline constexpr const char* kRightImage = "r_img";
inline constexpr const char* kSegmentationImage = "segm";
inline constexpr const char* kDepthImage = "depth";  // vision: (N,H,W) float32, mm
inline constexpr const char* kVisionTime = "time";  // vision: (N) s
}  // namespace column

// Attributes of kMetadataGroup (MetadataIo.cpp writes and reads them).
namespace attribute {
inline constexpr const char* kAnatomy = "anatomy";
inline constexpr const char* kAnatomySha256 = "anatomy_sha256";
inline constexpr const char* kBatchSeconds = "batch_seconds";
inline constexpr const char* kCreatedUtc = "created_utc";
inline constexpr const char* kDims = "dims";
inline constexpr const char* kDirection = "direction";
inline constexpr const char* kFileIndex = "file_index";
inline constexpr const char* kOrigin = "origin";
inline constexpr const char* kParticipant = "participant";
inline constexpr const char* kPoseLayout = "pose_layout";
inline constexpr const char* kSchema = "schema";
inline constexpr const char* kSchemaExtensions = "schema_extensions";
inline constexpr const char* kSchemaVersion = "schema_version";
inline constexpr const char* kSessionId = "session_id";
inline constexpr const char* kSoftwareVersion = "software_version";
inline constexpr const char* kSpacingMm = "spacing_mm";
inline constexpr const char* kTimeUnit = "time_unit";
}  // namespace attribute

// Fixed-length string columns. SWMR writing cannot safely append variable-length data (the
// global heap it lives in is outside SWMR's flush ordering), so event and burr strings are
// NUL-padded fixed-size fields; longer text is cut at a UTF-8 character boundary.
inline constexpr std::size_t kEventKindBytes = 32;
inline constexpr std::size_t kEventValueBytes = 64;
inline constexpr std::size_t kBurrTypeBytes = 16;

// File name of batch `index` of a session: "<session>_<NNNN>.h5".
std::string batchFileName(const std::string& sessionId, int index);

}  // namespace fivrs::recording
