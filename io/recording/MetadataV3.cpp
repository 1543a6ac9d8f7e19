#include "MetadataV3.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "Hdf5Util.h"
#include "RecordingSchema.h"

namespace fivrs::recording {

namespace {

constexpr double kPi = 3.14159265358979323846;

void writeMatrix(H5::Group& g, const char* name, const double* values, hsize_t rows, hsize_t cols) {
  const hsize_t shape[2] = {rows, cols};
  H5::DataSet d = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, shape));
  d.write(values, H5::PredType::NATIVE_DOUBLE);
}

H5::DataSet writeScalar(H5::Group& g, const char* name, double value) {
  H5::DataSet d = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
  d.write(&value, H5::PredType::NATIVE_DOUBLE);
  return d;
}

// A scalar variable-length UTF-8 string, as h5py stores FIVRS's README (create_dataset(data=str)).
void writeText(H5::Group& g, const char* name, const std::string& text) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  H5::DataSet d = g.createDataSet(name, type, H5::DataSpace(H5S_SCALAR));
  const char* data = text.c_str();
  d.write(&data, type);
}

std::string readme(const RecordingCameraModel& camera) {
  std::ostringstream r;
  r << "FIVRS v3 metadata written by the FIVRS Workstation; /metadata holds the same session's full description.\n"
       "Units: positions in millimetres (not FIVRS's metres), in the anatomy's LPS patient frame; times in seconds of "
       "simulation time since the session start, one clock for every group.\n"
       "Poses: [x, y, z, qx, qy, qz, qw], T_anatomy_object (the object's frame in the anatomy frame); the camera's "
       "frame is VTK/OpenGL's: x right, y up, looking along -z.\n"
       "camera_intrinsic: 3x3 pinhole matrix K of a "
    << camera.width << "x" << camera.height << " image, f = H / (2 tan(fva / 2)) with the vertical view angle fva = "
    << camera.verticalViewAngleDeg
    << " degrees, principal point (W/2, H/2); pixel (u, v) is column u, row v from the top as stored, its centre "
       "at (u + 0.5, v + 0.5).\n"
       "camera_extrinsic: T_cv_camera, which pre-multiplies recorded camera poses' frames into OpenCV's convention "
       "(x right, y down, looking along +z): T_anatomy_cv = T(camera_pose) * inverse(camera_extrinsic).\n";
  if (camera.stereoBaselineMm > 0)
    r << "baseline: the stereo pair's base in mm (l_img and r_img, off-axis eyes converging on the head camera's "
         "focal point).\n";
  r << "depth (/vision_data/continuous_data/depth): (N, H, W) float32 in mm, stored as FIVRS stores it: the z of "
       "each pixel's surface point in the OpenCV camera frame (distance along the view axis), 0 where no surface; "
       "the point is depth * inverse(K) * [u + 0.5, v + 0.5, 1].\n"
       "segm: each surface's segment colour (/metadata/segments), the drill in grey (128, 128, 128).\n"
       "voxel_volume: volume of one voxel of the anatomy grid in mm^3 (the product of its spacing).\n"
       "voxels_removed/voxel_color: RGBA (uint8) of the removed voxel's segment, (255, 255, 255, 255) for unlabelled "
       "material; voxel_removed is the voxel's i, j, k on the anatomy grid (/metadata dims, spacing_mm, origin, "
       "direction).\n";
  if (!camera.imagesRecorded)
    r << "No camera images are recorded in this session: camera_intrinsic describes the main view's camera at "
         "FIVRS's image size.\n";
  return r.str();
}

}  // namespace

VoxelColours::VoxelColours(const RecordingMetadata& meta) {
  const auto byte = [](double c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); };
  for (const SegmentInfo& s : meta.segments)
    entries_.push_back({s.layer, s.labelValue, {byte(s.colour.r), byte(s.colour.g), byte(s.colour.b), 255}});
}

std::array<std::uint8_t, 4> VoxelColours::of(int32_t layer, int32_t label) const {
  for (const Entry& e : entries_)
    if (e.layer == layer && e.label == label) return e.rgba;
  return {255, 255, 255, 255};
}

std::array<double, 9> cameraIntrinsic(const RecordingCameraModel& camera) {
  const double fva = camera.verticalViewAngleDeg * kPi / 180.0;
  const double focal = camera.height / (2.0 * std::tan(fva / 2.0));
  return {focal, 0.0, camera.width / 2.0, 0.0, focal, camera.height / 2.0, 0.0, 0.0, 1.0};
}

std::array<double, 16> cameraExtrinsic() {
  return {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1};
}

void writeMetadataV3(H5::H5File& file, const RecordingMetadata& meta, const RecordingCameraModel& camera) {
  H5::Group g = ensureGroup(file, kMetadataV3Group);
  writeMatrix(g, v3::kCameraIntrinsic, cameraIntrinsic(camera).data(), 3, 3);
  writeMatrix(g, v3::kCameraExtrinsic, cameraExtrinsic().data(), 4, 4);
  if (camera.stereoBaselineMm > 0) writeScalar(g, v3::kBaseline, camera.stereoBaselineMm);
  H5::DataSet volume = writeScalar(g, v3::kVoxelVolume, meta.geometry.voxelVolumeMm3());
  H5::StrType units(H5::PredType::C_S1, H5T_VARIABLE);
  units.setCset(H5T_CSET_UTF8);
  H5::Attribute a = volume.createAttribute("units", units, H5::DataSpace(H5S_SCALAR));
  const std::string mm3 = "mm^3";
  a.write(units, mm3);
  writeText(g, v3::kReadme, readme(camera));
}

}  // namespace fivrs::recording
