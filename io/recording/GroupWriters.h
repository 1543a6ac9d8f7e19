#pragma once
// One writer per recording group (RecordingSchema.h): each creates its datasets empty when the
// file is created (every file has every group, so readers need no special cases), buffers the
// rows it is given, and appends them on write().
#include <H5Cpp.h>

#include <memory>
#include <string>
#include <vector>

#include "Hdf5Column.h"
#include "MetadataV3.h"
#include "StorageLayout.h"
#include "sim/streams/SimulationOutput.h"

namespace fivrs::recording {

class GroupWriter {
 public:
  virtual ~GroupWriter();
  GroupWriter(const GroupWriter&) = delete;
  GroupWriter& operator=(const GroupWriter&) = delete;
  // Appends every buffered row.
  void write();
  // Appends the rows due (Hdf5Column::rowsDue, the same number in every column of the group,
  // which all share one chunk layout), so that readers always see the group's columns equally long.
  void writeDue(int holdCommits);
  // Closes the datasets and the group; throws what HDF5 reports (their chunks are written here).
  void close();
  std::size_t pendingRows() const;
  std::size_t pendingBytes() const;

 protected:
  GroupWriter(H5::H5File& file, const std::string& path);
  Hdf5Column* column(const char* name, const H5::DataType& type, hsize_t width, const ColumnLayout& layout);
  // Names `target`'s dataset `name` in this group too (a hard link: one dataset, two paths) and
  // returns null: the rows are written through `target`.
  Hdf5Column* link(const char* name, const Hdf5Column& target);

 private:
  H5::Group group_;
  std::vector<std::unique_ptr<Hdf5Column>> columns_;
};

// voxels_removed: voxel_removed (K,3) int32, voxel_label, voxel_color (K,4) uint8 RGBA of the
// segment (colours from the metadata's segment table), voxel_time_stamp, event_index; and
// (extension) voxel_layer, which with voxel_label names the segment on multi-layer segmentations.
class RemovalWriter : public GroupWriter {
 public:
  RemovalWriter(H5::H5File& file, const StorageLayout& layout, const RecordingMetadata& meta);
  void add(const sim::VoxelRemoval& r);

 private:
  VoxelColours colours_;
  Hdf5Column *ijk_, *label_, *color_, *layer_, *time_, *index_;
};

// voxels_restored (extension): voxel_restored (K,3), voxel_label, voxel_layer, time_stamp and
// removals_before, the number of removals applied before this restoration (exact replay of undo).
class RestorationWriter : public GroupWriter {
 public:
  RestorationWriter(H5::H5File& file, const StorageLayout& layout);
  void add(const sim::VoxelRestoration& r);

 private:
  Hdf5Column *ijk_, *label_, *layer_, *time_, *before_;
};

// burr_change: burr_size (mm diameter), burr_type ("cutting"/"diamond"), time_stamp.
class BurrWriter : public GroupWriter {
 public:
  BurrWriter(H5::H5File& file, const StorageLayout& layout);
  void add(double time, const sim::Burr& burr);

 private:
  Hdf5Column *size_, *type_, *time_;
};

// drill_force_feedback: wrench (F,6) force N, torque N*m; time_stamp, or (sharedTime) a link to
// the dataset of times another writer writes (PoseWriter::time()).
class WrenchWriter : public GroupWriter {
 public:
  WrenchWriter(H5::H5File& file, const StorageLayout& layout, const Hdf5Column* sharedTime = nullptr);
  void add(double time, const Vec3& force, const Vec3& torque);

 private:
  Hdf5Column *wrench_, *time_;
};

// events: time_stamp, kind, value; and (extension) value_number, the event's number (warning
// distance in mm, voxels restored) that the text value does not carry.
class EventWriter : public GroupWriter {
 public:
  EventWriter(H5::H5File& file, const StorageLayout& layout);
  void add(double time, const std::string& kind, const std::string& value, double number);

 private:
  Hdf5Column *time_, *kind_, *value_, *number_;
};

// high_frequency_poses/<object>_pose: time_stamp, pose (P,7) x, y, z, qx, qy, qz, qw. With
// sharedTime, time_stamp is a link to that dataset of times, written by its own writer.
class PoseWriter : public GroupWriter {
 public:
  PoseWriter(H5::H5File& file, const std::string& object, const StorageLayout& layout,
             const Hdf5Column* sharedTime = nullptr);
  void add(double time, const sim::Pose& pose);
  const Hdf5Column* time() const { return time_; }

 private:
  Hdf5Column *time_, *pose_;
};

}  // namespace fivrs::recording
