#include "RecordingMetadata.h"

#include <QDir>
#include <QFileInfo>

#ifndef FIVRS_VERSION
#define FIVRS_VERSION "unknown"
#endif

namespace fivrs::recording {

std::string RecordingMetadata::defaultSoftwareVersion() { return std::string("fivrs ") + FIVRS_VERSION; }

std::string RecordingMetadata::anatomyName(const Dataset& dataset, const std::string& sha) {
  if (dataset.format == "demo") return dataset.id;
  if (dataset.format == "dicom") return "dicom-series-" + sha.substr(0, 12);
  if (!dataset.sourcePath.empty()) {
    const QFileInfo info(QString::fromStdString(dataset.sourcePath));
    const QString name = info.fileName().isEmpty() ? QDir(info.filePath()).dirName() : info.fileName();
    if (!name.isEmpty()) return name.toStdString();
  }
  return "unnamed-" + sha.substr(0, 12);
}

RecordingMetadata RecordingMetadata::fromDataset(const Dataset& dataset, const std::string& sha,
                                                 const std::string& participant) {
  RecordingMetadata m;
  m.participant = participant;
  m.anatomy = anatomyName(dataset, sha);
  m.anatomySha256 = sha;
  m.geometry = dataset.geometry();
  if (dataset.segmentation) {
    for (const Segment& s : dataset.segmentation->segments()) {
      SegmentInfo info;
      info.labelValue = s.labelValue;
      info.layer = s.layer;
      info.name = s.name;
      info.colour = s.color;
      info.critical = s.critical;
      m.segments.push_back(info);
    }
  }
  return m;
}

std::string RecordingMetadata::segmentName(int32_t index) const {
  if (index < 0 || index >= static_cast<int32_t>(segments.size())) return {};
  return segments[static_cast<std::size_t>(index)].name;
}

int32_t RecordingMetadata::findSegment(int32_t layer, int32_t labelValue) const {
  for (std::size_t n = 0; n < segments.size(); ++n)
    if (segments[n].layer == layer && segments[n].labelValue == labelValue) return static_cast<int32_t>(n);
  return -1;
}

}  // namespace fivrs::recording
