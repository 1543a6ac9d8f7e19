#include "GroupWriters.h"

#include "Hdf5Util.h"
#include "RecordingSchema.h"

namespace fivrs::recording {

// The C++ API's type constants are made during its own static initialisation: use them where
// needed, never bind them to statics of ours (initialisation order across libraries is unknown).
#define kI32 H5::PredType::NATIVE_INT32
#define kU64 H5::PredType::NATIVE_UINT64
#define kF64 H5::PredType::NATIVE_DOUBLE

GroupWriter::GroupWriter(H5::H5File& file, const std::string& path) : group_(ensureGroup(file, path)) {}

Hdf5Column* GroupWriter::column(const char* name, const H5::DataType& type, hsize_t width,
                                const ColumnLayout& layout) {
  columns_.push_back(std::make_unique<Hdf5Column>(group_, name, type, width, layout));
  return columns_.back().get();
}

Hdf5Column* GroupWriter::link(const char* name, const Hdf5Column& target) {
  if (H5Lcreate_hard(target.id(), ".", group_.getId(), name, H5P_DEFAULT, H5P_DEFAULT) < 0)
    throw H5::GroupIException("GroupWriter::link", std::string("cannot link ") + name);
  return nullptr;
}

GroupWriter::~GroupWriter() {
  columns_.clear();
  try {
    group_.close();
  } catch (const H5::Exception&) {
    // Only after a failure that was reported already; never print from a destructor.
  }
}

void GroupWriter::close() {
  for (auto& c : columns_) c->close();
  group_.close();
}

void GroupWriter::write() {
  for (auto& c : columns_) c->write();
}

void GroupWriter::writeDue(int holdCommits) {
  if (columns_.empty()) return;
  const std::size_t rows = columns_.front()->rowsDue(holdCommits);
  for (auto& c : columns_) c->write(rows);
}

std::size_t GroupWriter::pendingBytes() const {
  std::size_t n = 0;
  for (const auto& c : columns_) n += c->pendingBytes();
  return n;
}

std::size_t GroupWriter::pendingRows() const { return columns_.empty() ? 0 : columns_.front()->pendingRows(); }

RemovalWriter::RemovalWriter(H5::H5File& file, const StorageLayout& layout, const RecordingMetadata& meta)
    : GroupWriter(file, kRemovalsGroup),
      colours_(meta),
      ijk_(column(column::kVoxelRemoved, kI32, 3, layout.voxels)),
      label_(column(column::kVoxelLabel, kI32, 0, layout.voxels)),
      color_(column(column::kVoxelColor, H5::PredType::NATIVE_UINT8, 4, layout.voxels)),
      layer_(column(column::kVoxelLayer, kI32, 0, layout.voxels)),
      time_(column(column::kVoxelTimeStamp, kF64, 0, layout.voxelTimes)),
      index_(column(column::kEventIndex, kU64, 0, layout.voxels)) {}

void RemovalWriter::add(const sim::VoxelRemoval& r) {
  const int32_t ijk[3] = {r.i, r.j, r.k};
  ijk_->add(ijk);
  label_->add(&r.label);
  color_->add(colours_.of(r.layer, r.label).data());
  layer_->add(&r.layer);
  time_->add(&r.time);
  index_->add(&r.eventIndex);
}

RestorationWriter::RestorationWriter(H5::H5File& file, const StorageLayout& layout)
    : GroupWriter(file, kRestorationsGroup),
      ijk_(column(column::kVoxelRestored, kI32, 3, layout.voxels)),
      label_(column(column::kVoxelLabel, kI32, 0, layout.voxels)),
      layer_(column(column::kVoxelLayer, kI32, 0, layout.voxels)),
      time_(column(column::kTimeStamp, kF64, 0, layout.voxelTimes)),
      before_(column(column::kRemovalsBefore, kU64, 0, layout.voxels)) {}

void RestorationWriter::add(const sim::VoxelRestoration& r) {
  const int32_t ijk[3] = {r.i, r.j, r.k};
  ijk_->add(ijk);
  label_->add(&r.label);
  layer_->add(&r.layer);
  time_->add(&r.time);
  before_->add(&r.removalsBefore);
}

BurrWriter::BurrWriter(H5::H5File& file, const StorageLayout& layout)
    : GroupWriter(file, kBurrGroup),
      size_(column(column::kBurrSize, kF64, 0, layout.sparse)),
      type_(column(column::kBurrType, fixedStringType(kBurrTypeBytes), 0, layout.sparse)),
      time_(column(column::kTimeStamp, kF64, 0, layout.sparse)) {}

void BurrWriter::add(double time, const sim::Burr& burr) {
  char type[kBurrTypeBytes];
  copyFixed(type, sizeof type, sim::burrTypeName(burr.type));
  size_->add(&burr.diameterMm);
  type_->add(type);
  time_->add(&time);
}

WrenchWriter::WrenchWriter(H5::H5File& file, const StorageLayout& layout, const Hdf5Column* sharedTime)
    : GroupWriter(file, kForceGroup),
      wrench_(column(column::kWrench, kF64, 6, layout.continuous)),
      time_(sharedTime ? link(column::kTimeStamp, *sharedTime) : column(column::kTimeStamp, kF64, 0, layout.continuous)) {}

void WrenchWriter::add(double time, const Vec3& force, const Vec3& torque) {
  const double w[6] = {force[0], force[1], force[2], torque[0], torque[1], torque[2]};
  wrench_->add(w);
  if (time_) time_->add(&time);
}

EventWriter::EventWriter(H5::H5File& file, const StorageLayout& layout)
    : GroupWriter(file, kEventsGroup),
      time_(column(column::kTimeStamp, kF64, 0, layout.sparse)),
      kind_(column(column::kKind, fixedStringType(kEventKindBytes), 0, layout.sparse)),
      value_(column(column::kValue, fixedStringType(kEventValueBytes), 0, layout.sparse)),
      number_(column(column::kValueNumber, kF64, 0, layout.sparse)) {}

void EventWriter::add(double time, const std::string& kind, const std::string& value, double number) {
  char k[kEventKindBytes];
  char v[kEventValueBytes];
  copyFixed(k, sizeof k, kind);
  copyFixed(v, sizeof v, value);
  time_->add(&time);
  kind_->add(k);
  value_->add(v);
  number_->add(&number);
}

PoseWriter::PoseWriter(H5::H5File& file, const std::string& object, const StorageLayout& layout,
                       const Hdf5Column* sharedTime)
    : GroupWriter(file, std::string(kPosesGroup) + "/" + object),
      time_(sharedTime ? link(column::kTimeStamp, *sharedTime) : column(column::kTimeStamp, kF64, 0, layout.continuous)),
      pose_(column(column::kPose, kF64, 7, layout.continuous)) {}

void PoseWriter::add(double time, const sim::Pose& p) {
  const double row[7] = {p.position[0], p.position[1], p.position[2], p.rotation[0],
                         p.rotation[1], p.rotation[2], p.rotation[3]};
  if (time_) time_->add(&time);
  pose_->add(row);
}

}  // namespace fivrs::recording
