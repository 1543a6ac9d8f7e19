#include "RecordingFile.h"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "Hdf5Util.h"
#include "MetadataIo.h"
#include "RecordingSchema.h"

namespace fivrs::recording {

RecordingFile::RecordingFile(const std::string& path, const RecordingMetadata& meta, int fileIndex,
                             const FileOptions& options)
    : path_(path), reserveBytes_(options.reserveBytes), holdCommits_(options.storage.partialChunkHoldCommits) {
  checkFreeSpace();
  try {
    create(meta, fileIndex, options);
    reserve();
  } catch (...) {
    // A file that could not be made whole is ours (H5F_ACC_EXCL) and holds nothing: remove it
    // rather than leave a half-written file behind.
    if (file_) {
      abandon();
      std::remove(path_.c_str());
    }
    throw;
  }
}

// On a nearly full disk even creating a file could fail half-way; ask first.
void RecordingFile::checkFreeSpace() const {
  std::string folder = path_.substr(0, path_.find_last_of('/') + 1);
  if (folder.empty()) folder = ".";
  struct statvfs fs {};
  if (::statvfs(folder.c_str(), &fs) != 0) return;  // the create will say what is wrong
  const auto available = static_cast<unsigned long long>(fs.f_bavail) * fs.f_frsize;
  const unsigned long long needed = reserveBytes_ + (1u << 20);
  if (available < needed)
    throw RecordingSpaceError("no room for " + path_ + " (" + std::to_string(available >> 10) + " kB free, " +
                              std::to_string(needed >> 10) + " kB needed)");
}

void RecordingFile::create(const RecordingMetadata& meta, int fileIndex, const FileOptions& options) {
  try {
    const H5::FileAccPropList access = fileAccess(options.swmr);
    // H5F_ACC_EXCL: fails when the file exists, so nothing is ever overwritten, even by a race.
    file_ = std::make_unique<H5::H5File>(path_, H5F_ACC_EXCL, H5::FileCreatPropList::DEFAULT, access);
    open_ = true;
    writeMetadata(*file_, meta, fileIndex, currentUtc());
    writeMetadataV3(*file_, meta, options.camera);
    const StorageLayout& s = options.storage;
    removals_ = std::make_unique<RemovalWriter>(*file_, s, meta);
    restorations_ = std::make_unique<RestorationWriter>(*file_, s);
    burrs_ = std::make_unique<BurrWriter>(*file_, s);
    events_ = std::make_unique<EventWriter>(*file_, s);
    // One DrillState makes a drill pose, a burr pose and a wrench at one time: the three groups'
    // time_stamp are one dataset (hard links), written once (a third of the poses' bytes).
    drillPoses_ = std::make_unique<PoseWriter>(*file_, kDrillPose, s);
    burrPoses_ = std::make_unique<PoseWriter>(*file_, kBurrPose, s, drillPoses_->time());
    wrenches_ = std::make_unique<WrenchWriter>(*file_, s, drillPoses_->time());
    criticalDistances_ = std::make_unique<CriticalDistanceWriter>(*file_, meta, s, drillPoses_->time());
    temperatures_ = std::make_unique<TemperatureWriter>(*file_, meta, s, drillPoses_->time());
    cameraPoses_ = std::make_unique<PoseWriter>(*file_, kCameraPose, s);
    if (options.gaze) gaze_ = std::make_unique<GazeGroups>(*file_, s);
    if (options.cameraWidth > 0 && options.cameraHeight > 0)
      vision_ = std::make_unique<VisionWriter>(*file_, options.cameraWidth, options.cameraHeight,
                                               options.cameraCompression);
    // SWMR writing allows no new objects or attributes afterwards: everything exists by now.
    // Starting it also flushes, so the empty file is complete on disk from here on.
    if (options.swmr) {
      if (H5Fstart_swmr_write(file_->getId()) < 0) throw H5::FileIException("H5Fstart_swmr_write", "failed");
    } else {
      file_->flush(H5F_SCOPE_GLOBAL);
    }
  } catch (const H5::Exception& e) {
    fail("cannot create", e);
  }
}

RecordingFile::~RecordingFile() {
  QuietHdf5Errors quiet;
  try {
    if (open_) close();
  } catch (...) {
    // Destruction after a failure: the error was reported when it happened.
  }
  abandon();
}

std::vector<GroupWriter*> RecordingFile::writers() const {
  std::vector<GroupWriter*> all{drillPoses_.get(), burrPoses_.get(), cameraPoses_.get(), wrenches_.get(), criticalDistances_.get(), temperatures_.get(),
                                removals_.get(),   restorations_.get(), burrs_.get(),    events_.get()};
  if (gaze_)
    for (GroupWriter* w : gaze_->writers()) all.push_back(w);
  return all;
}

void RecordingFile::add(const sim::DrillState& s) {
  drillPoses_->add(s.time, s.goal);
  burrPoses_->add(s.time, s.burr);
  wrenches_->add(s.time, s.force, s.torque);
  criticalDistances_->add(s);
  temperatures_->add(s);
}

bool RecordingFile::add(const CameraFrame& frame) {
  if (!open_ || !vision_) return false;
  try {
    if (!vision_->add(frame)) return false;
  } catch (const H5::Exception& e) {
    fail("cannot write camera frames to", e);
  }
  reserve();
  return true;
}

std::size_t RecordingFile::pendingRows() const {
  if (!open_) return 0;
  // One DrillState makes a drill pose, a burr pose and a wrench row: count it once.
  return removals_->pendingRows() + restorations_->pendingRows() + burrs_->pendingRows() +
         events_->pendingRows() + drillPoses_->pendingRows() + (gaze_ ? gaze_->pendingRows() : 0);
}

std::size_t RecordingFile::pendingBytes() const {
  if (!open_) return 0;
  std::size_t n = 0;
  for (const GroupWriter* w : writers()) n += w->pendingBytes();
  return n;
}

void RecordingFile::commit() {
  if (!open_) return;
  try {
    for (GroupWriter* w : writers()) w->writeDue(holdCommits_);
    file_->flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    fail("cannot write to", e);
  }
  reserve();
}

// fallocate, not posix_fallocate: glibc's fallback writes zeros where the file system cannot
// allocate, which would be slow on every flush; such file systems simply get no reserve.
void RecordingFile::reserve() {
  if (!reserveSupported_ || reserveBytes_ == 0) return;
  haddr_t eoa = 0;
  int* fd = nullptr;
  if (H5Fget_eoa(file_->getId(), &eoa) < 0 ||
      H5Fget_vfd_handle(file_->getId(), H5P_DEFAULT, reinterpret_cast<void**>(&fd)) < 0 || !fd) {
    H5Eclear2(H5E_DEFAULT);
    reserveSupported_ = false;
    return;
  }
  if (::fallocate(*fd, 0, 0, static_cast<off_t>(eoa + reserveBytes_)) == 0) return;
  const int error = errno;
  if (error == EOPNOTSUPP || error == ENOSYS) {
    reserveSupported_ = false;
    return;
  }
  throw RecordingSpaceError("no room to go on writing " + path_ + " (" + std::strerror(error) + ", " +
                            std::to_string(reserveBytes_ >> 10) + " kB needed beyond its " +
                            std::to_string(eoa >> 10) + " kB)");
}

void RecordingFile::close() {
  if (!open_) return;
  open_ = false;  // whatever happens next, never try again
  try {
    for (GroupWriter* w : writers()) w->write();
    // Datasets first, so that their errors (a last chunk that does not fit) are seen here.
    for (GroupWriter* w : writers()) w->close();
    if (vision_) vision_->close();
  } catch (const H5::Exception& e) {
    fail("cannot close", e);
  }
  closeHandle();
  dropReserve();
}

// HDF5 does not shrink a file whose blocks reach past its end (the reserve): cut the file back to
// the end HDF5 recorded, read from the closed file itself.
void RecordingFile::dropReserve() const {
  if (!reserveSupported_ || reserveBytes_ == 0) return;
  haddr_t eoa = 0;
  try {
    H5::H5File f(path_, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, fileAccess(false));
    if (H5Fget_eoa(f.getId(), &eoa) < 0) eoa = 0;
  } catch (const H5::Exception&) {
    H5Eclear2(H5E_DEFAULT);
    return;
  }
  if (eoa > 0) (void)::truncate(path_.c_str(), static_cast<off_t>(eoa));
}

void RecordingFile::closeHandle() {
  if (!file_) return;
  try {
    file_->close();
    file_.reset();
  } catch (const H5::Exception& e) {
    // Let go of the handle without closing it again (see file_). What the last successful
    // flush put on disk stays consistent: SWMR orders every metadata write.
    (void)file_.release();
    fail("cannot close", e);
  }
}

void RecordingFile::abandon() noexcept {
  QuietHdf5Errors quiet;
  open_ = false;
  // The writers' datasets close quietly (Hdf5Column's destructor); buffered rows are dropped.
  removals_.reset();
  restorations_.reset();
  burrs_.reset();
  wrenches_.reset();
  events_.reset();
  drillPoses_.reset();
  burrPoses_.reset();
  cameraPoses_.reset();
  gaze_.reset();
  vision_.reset();
  try {
    closeHandle();
  } catch (const std::exception&) {
  }
}

void RecordingFile::fail(const std::string& what, const H5::Exception& e) const {
  throw std::runtime_error(what + " " + path_ + ": " + hdf5ErrorText(e));
}

}  // namespace fivrs::recording
