#pragma once
// One batch file being written: created with every group of the schema and the metadata, then
// (SWMR mode) switched to single-writer/multiple-reader writing, in which HDF5 orders its
// metadata writes so that the file on disk is consistent after every flush, and readers may open
// it while it grows. Rows are buffered per group; commit() appends them and flushes, which makes
// everything so far durable against a kill.
//
// Disk space: HDF5 writes a larger end-of-file into the superblock before the data behind it,
// so a write that fails for lack of space leaves a file HDF5 refuses to open ("truncated file").
// That never happens here: after every flush the file holds a reserve of allocated blocks
// (fallocate) beyond its end, larger than what one commit writes. When the reserve cannot be
// had, commit() throws RecordingSpaceError *before* anything is written that might not fit, and
// the file can still be closed cleanly inside the space it holds.
#include <H5Cpp.h>

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "CriticalDistanceWriter.h"
#include "TemperatureWriter.h"
#include "GazeWriter.h"
#include "GroupWriters.h"
#include "MetadataV3.h"
#include "RecordingMetadata.h"
#include "StorageLayout.h"
#include "VisionWriter.h"
#include "sim/streams/SimulationOutput.h"

namespace fivrs::recording {

struct FileOptions {
  StorageLayout storage;
  // SWMR writing (libver latest). Off: the 1.8-compatible format, flushed with H5Fflush only;
  // kept for the crash-safety comparison (recording_probe kill), not for use.
  bool swmr = true;
  // Allocated blocks kept beyond the end of the file; a commit must write less than this.
  std::size_t reserveBytes = 8u << 20;
  bool gaze = false;  // the /gaze_data groups (a session with an eye tracker)
  int cameraWidth = 0, cameraHeight = 0;  // /vision_data for frames of this size; 0: none
  CameraCompression cameraCompression = kDefaultCameraCompression;
  RecordingCameraModel camera;  // /metadata_v3's camera (MetadataV3.h)
};

// The disk (or the file size limit) has no room for the reserve: nothing was written that could
// damage the file, which close() can still finish.
class RecordingSpaceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RecordingFile {
 public:
  // Creates `path`, which must not exist (never overwrites), and takes its reserve. Throws
  // std::runtime_error (RecordingSpaceError without room) that names the file and says why.
  RecordingFile(const std::string& path, const RecordingMetadata& meta, int fileIndex, const FileOptions& options);
  ~RecordingFile();
  RecordingFile(const RecordingFile&) = delete;
  RecordingFile& operator=(const RecordingFile&) = delete;

  void add(const sim::VoxelRemoval& r) { removals_->add(r); }
  void add(const sim::VoxelRestoration& r) { restorations_->add(r); }
  void add(const sim::DrillState& s);  // drill_pose, burr_pose, drill_force_feedback, critical_distance
  void addEvent(double time, const std::string& kind, const std::string& value, double number) {
    events_->add(time, kind, value, number);
  }
  void addBurr(double time, const sim::Burr& burr) { burrs_->add(time, burr); }
  // False when the file has no /gaze_data (FileOptions::gaze) or the eye id is not 0 or 1.
  bool add(const sim::GazeSample& s) { return gaze_ ? (gaze_->add(s), true) : false; }
  bool add(const sim::PupilSample& s) { return gaze_ && gaze_->add(s); }
  // Writes the frame now (a frame is megabytes: not buffered) and renews the disk reserve, which
  // is larger than a frame. False when the file has no /vision_data or the frame's size differs.
  bool add(const CameraFrame& frame);
  void addCameraPose(double time, const sim::Pose& pose) { cameraPoses_->add(time, pose); }

  // Writes what is due (full chunks; rows of a chunk that is not full once they were held
  // through StorageLayout::partialChunkHoldCommits commits), flushes, renews the reserve. Throws RecordingSpaceError when the
  // reserve cannot be renewed (the data is flushed; close() next), std::runtime_error otherwise.
  void commit();
  // Writes what is pending and closes; the object is finished afterwards. Throws on failure.
  void close();
  // After a failure other than space: drops what is buffered and lets go of the file. Never
  // throws.
  void abandon() noexcept;

  const std::string& path() const { return path_; }
  // Items buffered and not yet written (a DrillState counts once).
  std::size_t pendingRows() const;
  // Bytes buffered: commit before this reaches a quarter of the reserve.
  std::size_t pendingBytes() const;
  std::size_t reserveBytes() const { return reserveBytes_; }

 private:
  void checkFreeSpace() const;
  void create(const RecordingMetadata& meta, int fileIndex, const FileOptions& options);
  std::vector<GroupWriter*> writers() const;
  void reserve();
  void closeHandle();
  void dropReserve() const;
  [[noreturn]] void fail(const std::string& what, const H5::Exception& e) const;

  std::string path_;
  std::size_t reserveBytes_;
  int holdCommits_;
  bool reserveSupported_ = true;
  // Heap-held so that a file whose H5Fclose failed can be let go of without a second close:
  // HDF5 1.10.8 crashes (H5F__close) when such a file is closed again.
  std::unique_ptr<H5::H5File> file_;
  bool open_ = false;
  std::unique_ptr<RemovalWriter> removals_;
  std::unique_ptr<RestorationWriter> restorations_;
  std::unique_ptr<BurrWriter> burrs_;
  std::unique_ptr<WrenchWriter> wrenches_;
  std::unique_ptr<EventWriter> events_;
  std::unique_ptr<PoseWriter> drillPoses_, burrPoses_, cameraPoses_;
  std::unique_ptr<CriticalDistanceWriter> criticalDistances_;
  std::unique_ptr<TemperatureWriter> temperatures_;
  std::unique_ptr<GazeGroups> gaze_;  // null without an eye tracker
  std::unique_ptr<VisionWriter> vision_;  // null without cameras
};

}  // namespace fivrs::recording
