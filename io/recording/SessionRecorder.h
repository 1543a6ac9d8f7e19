#pragma once
// Records one drilling session: a dedicated thread drains a SimulationChannel's lock-free rings
// every few milliseconds (so the haptic thread never waits on disk) and writes batch files
// "<session>_<NNNN>.h5" into a folder, a new one every `batchSeconds` of simulation time.
//
// Crash safety: files are written in HDF5 SWMR mode and committed (rows appended, flushed) every
// `flushSeconds` of wall time; rows of a chunk that is not full wait through up to 3 commits
// (Hdf5Column.h). A SIGKILL at any moment leaves every file readable (h5py: swmr=True for the one
// being written) and loses at most the last 0.8 s.
// Errors (unwritable folder, disk full): lastError() and onError say so, the thread keeps draining
// and drops what it cannot write (stats().dropped), files already written stay intact (the file
// being written when the disk fills is closed cleanly with what it has), and a new file is tried
// at the next batch boundary.
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "CameraCompression.h"
#include "CameraQueue.h"
#include "RecordingCamera.h"
#include "RecordingMetadata.h"
#include "StorageLayout.h"
#include "sim/streams/GazeQueue.h"
#include "sim/streams/SimulationChannel.h"

namespace fivrs::recording {

class RecordingFile;

struct RecorderOptions {
  std::string folder;            // created when missing
  // Else RecordingMetadata::sessionId, else the UTC start time; "-2", "-3"... is added when
  // files of that session exist in the folder already.
  std::string sessionId;
  double batchSeconds = 30.0;    // simulation seconds per file; <= 0: one file
  double flushSeconds = 0.2;     // wall seconds between commits (+ flush)
  int drainMilliseconds = 5;     // how often the rings are emptied
  // Disk blocks held beyond each file's end, so that running out of space is noticed before a
  // write that would damage the file (RecordingFile.h). Rows are committed before a quarter of
  // it is buffered.
  std::size_t reserveBytes = 8u << 20;
  StorageLayout storage;
  bool swmr = true;              // off only for the crash-safety comparison test
  // The burr mounted at the start; otherwise the first DrillState or BurrChange event tells.
  std::optional<sim::Burr> initialBurr;
  // An eye tracker is used: every file gets /gaze_data (GazeWriter.h), fed through gazeInput().
  bool gaze = false;
  // Gaze arrives later than the simulation's data (the tracker's processing and network), so
  // while gaze is recorded the other data wait for it up to this long (simulation seconds)
  // before they are routed: a sample then still finds the batch file whose time span holds it.
  // A sample later than that goes into the file being written. (What a kill loses grows by up
  // to this much too.)
  double gazeLagSeconds = 0.25;
  // The session records its cameras: every file gets /vision_data (VisionWriter.h) for frames of
  // this size, fed through cameraInput(). 0: no cameras.
  int cameraWidth = 0, cameraHeight = 0;
  CameraCompression cameraCompression = kDefaultCameraCompression;  // ChunkCompressor.h says what each costs
  // The camera /metadata_v3 describes (MetadataV3.h): its view angle and stereo base; its size is
  // cameraWidth x cameraHeight when cameras are recorded.
  RecordingCameraModel camera;
  // Called on the recorder thread (or in start()) with the message lastError() then returns.
  std::function<void(const std::string&)> onError;
};

struct RecorderStats {
  uint64_t states = 0, removals = 0, restorations = 0, events = 0, burrChanges = 0;  // handed to a file
  uint64_t gaze = 0, pupil = 0;  // handed to a file
  uint64_t cameraFrames = 0;     // handed to a file (frames the queue dropped: cameraInput().dropped())
  uint64_t dropped = 0;  // drained while no file could take them (after an error)
  uint64_t errors = 0;
};

class SessionRecorder {
 public:
  // The channel must outlive the recorder. Make it with ChannelOptions::occupancy = false: the
  // recorder has no use for fractional occupancy and only empties that ring (so a publisher that
  // waits for its consumers never waits for it).
  SessionRecorder(RecorderOptions options, RecordingMetadata metadata, sim::SimulationChannel& channel);
  ~SessionRecorder();  // stop()
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  // Creates the folder and the first file, then starts the thread. False when the first file
  // could not be created (lastError() says why); the thread runs anyway, so the simulation's
  // rings are still drained.
  bool start();
  // Drains what the simulation has published, writes it, closes the files. Call it after the
  // simulation has stopped publishing. Idempotent.
  void stop();

  bool ok() const { return stats_.errors.load() == 0; }
  std::string lastError() const;
  RecorderStats stats() const;
  // Paths of the files created so far, in order.
  std::vector<std::string> files() const;
  // The id actually used (after start()); unique in the folder.
  std::string sessionId() const;
  // Where the session puts eye-tracker samples (session clock), from any thread; they are
  // written by the recorder thread with everything else. Dropped (stats().dropped) unless
  // RecorderOptions::gaze.
  sim::GazeQueue& gazeInput() { return gazeInput_; }
  // Where the session puts camera frames (session clock), from any thread; written by the
  // recorder thread into /vision_data. Dropped unless RecorderOptions::cameraWidth is set.
  CameraQueue& cameraInput() { return cameraInput_; }

 private:
  template <typename T> struct Backlog {
    std::vector<T> items;
    std::size_t next = 0;
    bool empty() const { return next == items.size(); }
    std::size_t drainFrom(sim::SpscRing<T>* ring);
    std::size_t append(std::vector<T>& more);  // sorted by time (gaze: several producers)
    void compact();
  };
  struct Counters {
    std::atomic<uint64_t> states{0}, removals{0}, restorations{0}, events{0}, burrChanges{0}, dropped{0}, errors{0};
    std::atomic<uint64_t> gaze{0}, pupil{0}, cameraFrames{0};
  };

  void run();
  std::size_t drain();
  void route(bool final);
  void deliver(const sim::DrillState& s);
  void deliver(const sim::VoxelRemoval& r);
  void deliver(const sim::VoxelRestoration& r);
  void deliver(const sim::SimEvent& e);
  void deliver(const sim::GazeSample& s);
  void deliver(const sim::PupilSample& s);
  void deliver(const CameraFrame& f);
  void deliver(const CameraQueue::TimedPose& p);
  std::size_t drainGaze();
  double routeLimit(bool final) const;
  void noteBurr(double time, const sim::Burr& burr);
  void rotate(double time);
  bool openFile(double startTime);
  void commit();
  void closeFile();
  void fail(const std::string& message);

  RecorderOptions options_;
  RecordingMetadata meta_;
  sim::SimulationChannel& channel_;
  std::thread thread_;
  std::atomic<bool> stopRequested_{false};
  bool started_ = false;
  Counters stats_;
  mutable std::mutex mutex_;  // guards lastError_, files_ and meta_.sessionId (set by start())
  std::string lastError_;
  std::vector<std::string> files_;

  // Recorder thread only (and start(), before the thread exists).
  std::unique_ptr<RecordingFile> file_;
  int nextIndex_ = 0;
  double fileEnd_ = 0.0;
  double watermark_ = 0.0;  // newest DrillState time drained: items after it wait one cycle
  std::optional<sim::Burr> burr_;
  Backlog<sim::DrillState> states_;
  Backlog<sim::VoxelRemoval> removals_;
  Backlog<sim::VoxelRestoration> restorations_;
  Backlog<sim::SimEvent> events_;
  std::vector<sim::OccupancyChange> discard_;
  sim::GazeQueue gazeInput_;
  CameraQueue cameraInput_;
  std::deque<CameraFrame> frames_;  // taken from cameraInput_, in time order
  std::deque<CameraQueue::TimedPose> cameraPoses_;
  sim::GazeBatch gazeTaken_;
  Backlog<sim::GazeSample> gaze_;
  Backlog<sim::PupilSample> pupil_;
  double newestGaze_ = -std::numeric_limits<double>::infinity();  // newest gaze/pupil time drained
};

}  // namespace fivrs::recording
