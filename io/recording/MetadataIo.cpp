#include "MetadataIo.h"

#include <QDateTime>

#include <cstddef>
#include <stdexcept>

#include "Hdf5Util.h"
#include "RecordingSchema.h"

namespace fivrs::recording {

namespace {

// Memory layout of one /metadata/segments row.
struct SegmentRow {
  int32_t labelValue;
  int32_t layer;
  char* name;
  double colour[3];
  uint8_t critical;
};

H5::CompType segmentRowType() {
  H5::StrType name(H5::PredType::C_S1, H5T_VARIABLE);
  name.setCset(H5T_CSET_UTF8);
  const hsize_t three = 3;
  H5::CompType t(sizeof(SegmentRow));
  t.insertMember("label_value", offsetof(SegmentRow, labelValue), H5::PredType::NATIVE_INT32);
  t.insertMember("layer", offsetof(SegmentRow, layer), H5::PredType::NATIVE_INT32);
  t.insertMember("name", offsetof(SegmentRow, name), name);
  t.insertMember("colour", offsetof(SegmentRow, colour), H5::ArrayType(H5::PredType::NATIVE_DOUBLE, 1, &three));
  t.insertMember("critical", offsetof(SegmentRow, critical), H5::PredType::NATIVE_UINT8);
  return t;
}

// What the extensions to the FIVRS v3 layout are, for a reader that meets them unprepared.
const char* kExtensions =
    "voxels_removed/voxel_layer: label layer of voxel_label; "
    "voxels_restored: voxels given back by undo/reset, applied after the first removals_before removals; "
    "events/value_number: the event's number (warning distance mm, voxels restored); "
    "gaze_data/pupil_<eye>/diameter_is_mm: 1 when diameter is Pupil's diameter_3d (mm), 0 when its 2D diameter (px)";

}  // namespace

std::string currentUtc() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
}

void writeMetadata(H5::H5File& file, const RecordingMetadata& m, int fileIndex, const std::string& createdUtc) {
  H5::Group g = ensureGroup(file, kMetadataGroup);
  writeAttribute(g, attribute::kSchema, std::string(kSchemaName));
  writeAttribute(g, attribute::kSchemaVersion, int32_t{kSchemaVersion});
  writeAttribute(g, attribute::kSchemaExtensions, std::string(kExtensions));
  writeAttribute(g, attribute::kSessionId, m.sessionId);
  writeAttribute(g, attribute::kFileIndex, int32_t{fileIndex});
  writeAttribute(g, attribute::kSoftwareVersion, m.softwareVersion);
  writeAttribute(g, attribute::kCreatedUtc, createdUtc);
  writeAttribute(g, attribute::kParticipant, m.participant);
  writeAttribute(g, attribute::kAnatomy, m.anatomy);
  writeAttribute(g, attribute::kAnatomySha256, m.anatomySha256);
  writeAttribute(g, attribute::kBatchSeconds, m.batchSeconds);
  writeAttribute(g, attribute::kTimeUnit, std::string("s, simulation time since the session start"));
  writeAttribute(g, attribute::kPoseLayout, std::string("x, y, z (LPS mm), qx, qy, qz, qw"));
  const int32_t dims[3] = {m.geometry.dims[0], m.geometry.dims[1], m.geometry.dims[2]};
  writeAttribute(g, attribute::kDims, dims, {3});
  writeAttribute(g, attribute::kSpacingMm, m.geometry.spacing.data(), {3});
  writeAttribute(g, attribute::kOrigin, m.geometry.origin.data(), {3});
  // Row-major 3x3; column c is the LPS direction of index axis c (ImageGeometry).
  writeAttribute(g, attribute::kDirection, m.geometry.direction.data(), {3, 3});

  std::vector<SegmentRow> rows(m.segments.size());
  for (std::size_t n = 0; n < rows.size(); ++n) {
    const SegmentInfo& s = m.segments[n];
    rows[n] = {s.labelValue, s.layer, const_cast<char*>(s.name.c_str()),
               {s.colour.r, s.colour.g, s.colour.b}, static_cast<uint8_t>(s.critical ? 1 : 0)};
  }
  const hsize_t count = rows.size();
  const H5::CompType type = segmentRowType();
  H5::DataSet d = g.createDataSet("segments", type, H5::DataSpace(1, &count));
  if (count > 0) d.write(rows.data(), type);
}

FileMetadata readMetadata(const H5::H5File& file) {
  if (!pathExists(file, kMetadataGroup)) throw std::runtime_error("no /metadata group (not a FIVRS recording)");
  H5::Group g = file.openGroup(kMetadataGroup);
  FileMetadata out;
  RecordingMetadata& m = out.meta;
  const std::string schema = hasAttribute(g, attribute::kSchema) ? readStringAttribute(g, attribute::kSchema) : std::string();
  if (schema != kSchemaName)
    throw std::runtime_error("/metadata schema is '" + schema + "', not '" + kSchemaName + "'");
  m.schemaVersion = static_cast<int>(readNumberAttribute(g, attribute::kSchemaVersion, 1)[0]);
  if (m.schemaVersion < 1 || m.schemaVersion > kSchemaVersion)
    throw std::runtime_error("schema_version " + std::to_string(m.schemaVersion) + " is not supported (this build reads 1.." +
                             std::to_string(kSchemaVersion) + ")");
  m.sessionId = readStringAttribute(g, attribute::kSessionId);
  out.fileIndex = static_cast<int>(readNumberAttribute(g, attribute::kFileIndex, 1)[0]);
  m.softwareVersion = readStringAttribute(g, attribute::kSoftwareVersion);
  m.createdUtc = readStringAttribute(g, attribute::kCreatedUtc);
  m.participant = readStringAttribute(g, attribute::kParticipant);
  m.anatomy = readStringAttribute(g, attribute::kAnatomy);
  m.anatomySha256 = readStringAttribute(g, attribute::kAnatomySha256);
  if (hasAttribute(g, attribute::kBatchSeconds)) m.batchSeconds = readNumberAttribute(g, attribute::kBatchSeconds, 1)[0];
  const std::vector<double> dims = readNumberAttribute(g, attribute::kDims, 3);
  const std::vector<double> spacing = readNumberAttribute(g, attribute::kSpacingMm, 3);
  const std::vector<double> origin = readNumberAttribute(g, attribute::kOrigin, 3);
  const std::vector<double> direction = readNumberAttribute(g, attribute::kDirection, 9);
  for (int a = 0; a < 3; ++a) {
    m.geometry.dims[a] = static_cast<int>(dims[a]);
    m.geometry.spacing[a] = spacing[a];
    m.geometry.origin[a] = origin[a];
  }
  for (int n = 0; n < 9; ++n) m.geometry.direction[n] = direction[n];

  if (!pathExists(file, kSegmentsDataset)) throw std::runtime_error("no /metadata/segments");
  H5::DataSet d = file.openDataSet(kSegmentsDataset);
  const auto count = static_cast<std::size_t>(d.getSpace().getSimpleExtentNpoints());
  if (count == 0) return out;
  const H5::CompType type = segmentRowType();
  std::vector<SegmentRow> rows(count);
  d.read(rows.data(), type);
  for (const SegmentRow& r : rows) {
    SegmentInfo s;
    s.labelValue = r.labelValue;
    s.layer = r.layer;
    s.name = r.name ? r.name : "";
    s.colour = {r.colour[0], r.colour[1], r.colour[2]};
    s.critical = r.critical != 0;
    m.segments.push_back(s);
  }
  H5::DataSet::vlenReclaim(rows.data(), type, d.getSpace());
  return out;
}

}  // namespace fivrs::recording
