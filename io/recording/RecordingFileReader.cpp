#include "RecordingFileReader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "Hdf5Util.h"
#include "RecordingSchema.h"

namespace fivrs::recording {

namespace {

// `n` strings of a string dataset or attribute, fixed-length or variable-length (h5py writes
// either); `read(memType, buffer)` reads all of them into the buffer.
template <typename Read>
std::vector<std::string> readStrings(const H5::StrType& fileType, std::size_t n, const H5::DataSpace& space, Read read) {
  if (fileType.isVariableStr()) {
    std::vector<char*> raw(n, nullptr);
    H5::StrType memType(H5::PredType::C_S1, H5T_VARIABLE);
    read(memType, raw.data());
    std::vector<std::string> out;
    for (char* s : raw) out.emplace_back(s ? s : "");
    H5::DataSet::vlenReclaim(raw.data(), memType, space);
    return out;
  }
  const std::size_t bytes = fileType.getSize();
  std::vector<char> raw(n * bytes);
  read(fixedStringType(bytes), raw.data());
  return splitFixed(raw, bytes, n);
}

// The datasets of one group, checked for shape and read whole. Lengths may differ only in a file
// cut by a kill; rows() is the shortest.
class GroupReader {
 public:
  GroupReader(const H5::H5File& file, const std::string& path, std::string group)
      : file_(file), path_(path), group_(std::move(group)) {
    if (!pathExists(file_, group_)) throw error("no group " + group_);
  }

  bool has(const char* name) const { return pathExists(file_, group_ + "/" + name); }

  // width 0: (N); otherwise (N, width). Converted to T by HDF5 (any integer or float type).
  template <typename T> std::vector<T> numbers(const char* name, hsize_t width, const H5::PredType& type) {
    H5::DataSet d = open(name, width);
    const H5T_class_t cls = d.getTypeClass();
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) throw error(where(name) + " is not numeric");
    std::vector<T> values(static_cast<std::size_t>(lastRows_ * std::max<hsize_t>(width, 1)));
    if (!values.empty()) d.read(values.data(), type);
    return values;
  }

  std::vector<std::string> strings(const char* name) {
    H5::DataSet d = open(name, 0);
    if (d.getTypeClass() != H5T_STRING) throw error(where(name) + " is not a string dataset");
    const auto n = static_cast<std::size_t>(lastRows_);
    if (n == 0) return {};
    return readStrings(d.getStrType(), n, d.getSpace(),
                       [&](const H5::DataType& memType, void* buffer) { d.read(buffer, memType); });
  }

  std::size_t rows() const { return static_cast<std::size_t>(rows_); }
  bool uneven() const { return uneven_; }
  const std::string& group() const { return group_; }

 private:
  H5::DataSet open(const char* name, hsize_t width) {
    if (!has(name)) throw error("no dataset " + where(name));
    H5::DataSet d = file_.openDataSet(group_ + "/" + name);
    H5::DataSpace space = d.getSpace();
    const int rank = space.getSimpleExtentNdims();
    hsize_t dims[2] = {0, 0};
    if (rank == (width == 0 ? 1 : 2)) space.getSimpleExtentDims(dims);
    if (rank != (width == 0 ? 1 : 2) || (width != 0 && dims[1] != width))
      throw error(where(name) + " has the wrong shape (expected " +
                  (width == 0 ? std::string("(N)") : "(N, " + std::to_string(width) + ")") + ")");
    lastRows_ = dims[0];
    if (rows_ != std::numeric_limits<hsize_t>::max() && rows_ != dims[0]) uneven_ = true;
    rows_ = std::min(rows_, dims[0]);
    return d;
  }
  std::string where(const char* name) const { return group_ + "/" + name; }
  std::runtime_error error(const std::string& what) const { return std::runtime_error(path_ + ": " + what); }

  const H5::H5File& file_;
  const std::string& path_;
  std::string group_;
  hsize_t rows_ = std::numeric_limits<hsize_t>::max();
  hsize_t lastRows_ = 0;
  bool uneven_ = false;
};

void noteUneven(const GroupReader& g, const std::string& path, Recording& out) {
  if (g.uneven())
    out.warnings.push_back(path + ": datasets of " + g.group() + " differ in length (cut by a kill?); read " +
                           std::to_string(g.rows()) + " rows");
}

void readRemovals(const H5::H5File& f, const std::string& path, const RecordingMetadata& meta, Recording& out) {
  GroupReader g(f, path, kRemovalsGroup);
  const auto ijk = g.numbers<int32_t>(column::kVoxelRemoved, 3, H5::PredType::NATIVE_INT32);
  const auto label = g.numbers<int32_t>(column::kVoxelLabel, 0, H5::PredType::NATIVE_INT32);
  const auto time = g.numbers<double>(column::kVoxelTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
  const auto index = g.numbers<uint64_t>(column::kEventIndex, 0, H5::PredType::NATIVE_UINT64);
  // voxel_layer is ours; a file from elsewhere without it means one layer.
  const auto layer = g.has(column::kVoxelLayer) ? g.numbers<int32_t>(column::kVoxelLayer, 0, H5::PredType::NATIVE_INT32)
                                          : std::vector<int32_t>(g.rows(), 0);
  const std::size_t n = std::min(g.rows(), layer.size());
  for (std::size_t r = 0; r < n; ++r) {
    sim::VoxelRemoval v;
    v.time = time[r];
    v.i = ijk[3 * r];
    v.j = ijk[3 * r + 1];
    v.k = ijk[3 * r + 2];
    v.label = label[r];
    v.layer = layer[r];
    v.segmentIndex = meta.findSegment(v.layer, v.label);
    v.eventIndex = index[r];
    out.removals.push_back(v);
  }
  noteUneven(g, path, out);
}

void readRestorations(const H5::H5File& f, const std::string& path, Recording& out) {
  if (!pathExists(f, kRestorationsGroup)) return;  // an extension: absent in files from elsewhere
  GroupReader g(f, path, kRestorationsGroup);
  const auto ijk = g.numbers<int32_t>(column::kVoxelRestored, 3, H5::PredType::NATIVE_INT32);
  const auto label = g.numbers<int32_t>(column::kVoxelLabel, 0, H5::PredType::NATIVE_INT32);
  const auto layer = g.numbers<int32_t>(column::kVoxelLayer, 0, H5::PredType::NATIVE_INT32);
  const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
  const auto before = g.numbers<uint64_t>(column::kRemovalsBefore, 0, H5::PredType::NATIVE_UINT64);
  for (std::size_t r = 0; r < g.rows(); ++r) {
    sim::VoxelRestoration v;
    v.time = time[r];
    v.i = ijk[3 * r];
    v.j = ijk[3 * r + 1];
    v.k = ijk[3 * r + 2];
    v.label = label[r];
    v.layer = layer[r];
    v.removalsBefore = before[r];
    out.restorations.push_back(v);
  }
  noteUneven(g, path, out);
}

void readBurrs(const H5::H5File& f, const std::string& path, Recording& out) {
  GroupReader g(f, path, kBurrGroup);
  const auto size = g.numbers<double>(column::kBurrSize, 0, H5::PredType::NATIVE_DOUBLE);
  const auto type = g.strings(column::kBurrType);
  const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
  for (std::size_t r = 0; r < g.rows(); ++r) {
    const auto parsed = sim::parseBurrType(type[r]);
    if (!parsed) throw std::runtime_error(path + ": burr_change/burr_type '" + type[r] + "' is not cutting or diamond");
    out.burrChanges.push_back({time[r], sim::Burr{size[r], *parsed}});
  }
  noteUneven(g, path, out);
}

void readWrenches(const H5::H5File& f, const std::string& path, Recording& out) {
  GroupReader g(f, path, kForceGroup);
  const auto w = g.numbers<double>(column::kWrench, 6, H5::PredType::NATIVE_DOUBLE);
  const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
  for (std::size_t r = 0; r < g.rows(); ++r)
    out.wrenches.push_back({time[r], {w[6 * r], w[6 * r + 1], w[6 * r + 2]}, {w[6 * r + 3], w[6 * r + 4], w[6 * r + 5]}});
  noteUneven(g, path, out);
}

void readEvents(const H5::H5File& f, const std::string& path, Recording& out) {
  GroupReader g(f, path, kEventsGroup);
  const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
  const auto kind = g.strings(column::kKind);
  const auto value = g.strings(column::kValue);
  const auto number = g.has(column::kValueNumber) ? g.numbers<double>(column::kValueNumber, 0, H5::PredType::NATIVE_DOUBLE)
                                            : std::vector<double>(g.rows(), 0.0);
  for (std::size_t r = 0; r < std::min(g.rows(), number.size()); ++r) out.events.push_back({time[r], kind[r], value[r], number[r]});
  noteUneven(g, path, out);
}

void readPoses(const H5::H5File& f, const std::string& path, const char* object, std::vector<PoseSample>& poses,
               Recording& out) {
  GroupReader g(f, path, std::string(kPosesGroup) + "/" + object);
  const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
  const auto p = g.numbers<double>(column::kPose, 7, H5::PredType::NATIVE_DOUBLE);
  for (std::size_t r = 0; r < g.rows(); ++r) {
    const double* q = &p[7 * r];
    PoseSample s;
    s.time = time[r];
    s.pose.position = {q[0], q[1], q[2]};
    s.pose.rotation = {q[3], q[4], q[5], q[6]};
    poses.push_back(s);
  }
  noteUneven(g, path, out);
}

// The names in a group's `segments` attribute (critical_distance, temperature: a 1-D string
// array, or empty).
std::vector<std::string> structureNames(const H5::H5File& f, const std::string& path, const char* groupPath) {
  H5::Group group = f.openGroup(groupPath);
  if (!group.attrExists(kCriticalDistanceSegmentsAttribute)) return {};
  H5::Attribute a = group.openAttribute(kCriticalDistanceSegmentsAttribute);
  H5::DataSpace space = a.getSpace();
  if (space.getSimpleExtentType() == H5S_NULL) return {};
  if (a.getTypeClass() != H5T_STRING || space.getSimpleExtentNdims() != 1)
    throw std::runtime_error(path + ": " + groupPath + " has a `segments` attribute that is not a list of names");
  hsize_t n = 0;
  space.getSimpleExtentDims(&n);
  return readStrings(a.getStrType(), std::size_t(n), space,
                     [&](const H5::DataType& memType, void* buffer) { a.read(memType, buffer); });
}

// critical_distance, when the recording has it (older ones do not). Files of one session share
// the structures: a file that names others is reported, its rows skipped.
void readCriticalDistance(const H5::H5File& f, const std::string& path, Recording& out) {
  if (!pathExists(f, kCriticalDistanceGroup)) return;
  const std::vector<std::string> names = structureNames(f, path, kCriticalDistanceGroup);
  CriticalDistanceSeries& series = out.criticalDistance;
  if (series.time.empty() && series.segments.empty()) series.segments = names;
  if (names != series.segments) {
    out.warnings.push_back(path + ": its critical_distance names other structures than the session's first file; skipped");
    return;
  }
  if (names.empty()) return;
  GroupReader g(f, path, kCriticalDistanceGroup);
  const auto d = g.numbers<float>(column::kDistanceMm, names.size(), H5::PredType::NATIVE_FLOAT);
  const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
  series.time.insert(series.time.end(), time.begin(), time.begin() + long(g.rows()));
  series.distanceMm.insert(series.distanceMm.end(), d.begin(), d.begin() + long(g.rows() * names.size()));
  noteUneven(g, path, out);
}

// temperature, when the recording has it (older ones do not); as critical_distance.
void readTemperature(const H5::H5File& f, const std::string& path, Recording& out) {
  if (!pathExists(f, kTemperatureGroup)) return;
  const std::vector<std::string> names = structureNames(f, path, kTemperatureGroup);
  TemperatureSeries& series = out.temperature;
  if (series.time.empty() && series.segments.empty()) series.segments = names;
  if (names != series.segments) {
    out.warnings.push_back(path + ": its temperature names other structures than the session's first file; skipped");
    return;
  }
  GroupReader g(f, path, kTemperatureGroup);
  const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
  const auto burr = g.numbers<float>(column::kBurrC, 0, H5::PredType::NATIVE_FLOAT);
  const auto irrigation = g.numbers<uint8_t>(column::kIrrigation, 0, H5::PredType::NATIVE_UINT8);
  const long rows = long(g.rows());
  series.time.insert(series.time.end(), time.begin(), time.begin() + rows);
  series.burrC.insert(series.burrC.end(), burr.begin(), burr.begin() + rows);
  series.irrigation.insert(series.irrigation.end(), irrigation.begin(), irrigation.begin() + rows);
  if (!names.empty()) {
    const auto c = g.numbers<float>(column::kStructureC, names.size(), H5::PredType::NATIVE_FLOAT);
    series.structureC.insert(series.structureC.end(), c.begin(), c.begin() + rows * long(names.size()));
  }
  noteUneven(g, path, out);
}

// /gaze_data/gaze and every /gaze_data/pupil_<eye>, when the session had an eye tracker.
void readGaze(const H5::H5File& f, const std::string& path, Recording& out) {
  if (!pathExists(f, kGazeDataGroup)) return;
  if (pathExists(f, kGazeGroup)) {
    GroupReader g(f, path, kGazeGroup);
    const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
    const auto norm = g.numbers<double>(column::kNormPos, 2, H5::PredType::NATIVE_DOUBLE);
    const auto confidence = g.numbers<double>(column::kConfidence, 0, H5::PredType::NATIVE_DOUBLE);
    // Optional in INTERFACES.md: NaN rows (or no dataset) where the tracker sent no 3D point.
    const auto point = g.has(column::kGazePoint3d) ? g.numbers<double>(column::kGazePoint3d, 3, H5::PredType::NATIVE_DOUBLE)
                                              : std::vector<double>(3 * g.rows(), NAN);
    for (std::size_t r = 0; r < g.rows(); ++r) {
      sim::GazeSample s;
      s.time = time[r];
      s.normX = norm[2 * r];
      s.normY = norm[2 * r + 1];
      s.confidence = confidence[r];
      for (int c = 0; c < 3; ++c) s.point3d[c] = point[3 * r + std::size_t(c)];
      s.has3d = std::isfinite(s.point3d[0]) && std::isfinite(s.point3d[1]) && std::isfinite(s.point3d[2]);
      out.gaze.push_back(s);
    }
    noteUneven(g, path, out);
  }
  const H5::Group data = f.openGroup(kGazeDataGroup);
  const std::string prefix = std::string(kPupilGroupPrefix).substr(std::string(kGazeDataGroup).size() + 1);
  for (hsize_t n = 0; n < data.getNumObjs(); ++n) {
    const std::string name = data.getObjnameByIdx(n);
    if (name.rfind(prefix, 0) != 0) continue;
    char* end = nullptr;
    const long eye = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (end == name.c_str() + prefix.size() || *end != '\0') continue;  // not pupil_<number>
    GroupReader g(f, path, std::string(kGazeDataGroup) + "/" + name);
    const auto time = g.numbers<double>(column::kTimeStamp, 0, H5::PredType::NATIVE_DOUBLE);
    const auto diameter = g.numbers<double>(column::kDiameter, 0, H5::PredType::NATIVE_DOUBLE);
    const auto confidence = g.numbers<double>(column::kConfidence, 0, H5::PredType::NATIVE_DOUBLE);
    // Ours: without it (a file from elsewhere) the unit is unknown; Pupil's 3D detector gives mm.
    const auto mm = g.has(column::kDiameterIsMm) ? g.numbers<uint8_t>(column::kDiameterIsMm, 0, H5::PredType::NATIVE_UINT8)
                                            : std::vector<uint8_t>(g.rows(), 1);
    for (std::size_t r = 0; r < std::min(g.rows(), mm.size()); ++r)
      out.pupil.push_back({time[r], int(eye), diameter[r], mm[r] != 0, confidence[r]});
    noteUneven(g, path, out);
  }
}

}  // namespace

H5::H5File openRecordingFile(const std::string& path, bool* interrupted) {
  *interrupted = false;
  try {
    return H5::H5File(path, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, fileAccess(false));
  } catch (const H5::Exception&) {
    H5Eclear2(H5E_DEFAULT);
  }
  // A SWMR writer that was killed leaves the file marked as open for writing; SWMR read mode is
  // the documented way to read such a file (h5py: swmr=True).
  try {
    H5::H5File f(path, H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5::FileCreatPropList::DEFAULT, fileAccess(false));
    *interrupted = true;
    return f;
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot open as HDF5 (" + hdf5ErrorText(e) + ")");
  }
}

void readFileRows(const H5::H5File& f, const std::string& path, const RecordingMetadata& meta, Recording& out) {
  try {
    readRemovals(f, path, meta, out);
    readRestorations(f, path, out);
    readBurrs(f, path, out);
    readWrenches(f, path, out);
    readEvents(f, path, out);
    readPoses(f, path, kDrillPose, out.drillPoses, out);
    readPoses(f, path, kBurrPose, out.burrPoses, out);
    readPoses(f, path, kCameraPose, out.cameraPoses, out);
    readCriticalDistance(f, path, out);
    readTemperature(f, path, out);
    readGaze(f, path, out);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(path + ": cannot read (" + hdf5ErrorText(e) + ")");
  }
}

}  // namespace fivrs::recording
