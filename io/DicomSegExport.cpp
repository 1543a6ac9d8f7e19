#include "DicomSegExport.h"

#include "DataSource.h"
#include "io/dicomseg/DicomSegWriter.h"
#include "io/nrrd/SegNrrdStorage.h"

namespace fivrs {

bool exportDicomSeg(const std::string& segmentationPath, const std::string& referenceDicom, const std::string& outPath,
                    std::string* error) {
  const LoadResult loaded = loadDataSource(segmentationPath);
  if (!loaded.ok()) {
    *error = loaded.error;
    return false;
  }
  const Dataset* withSegments = nullptr;
  for (const auto& d : loaded.datasets)
    if (d->hasSegments() && !withSegments) withSegments = d.get();
  if (!withSegments) {
    *error = "'" + segmentationPath + "' holds no segments to write as DICOM SEG; pick a segmentation file (.seg.nrrd)";
    return false;
  }
  dicomseg::SegWriteOptions options;
  const SegNrrdMetadata metadata = segNrrdMetadataOf(withSegments->segmentation.get());
  for (const auto& [id, fields] : metadata.segmentFields)
    if (const auto tags = fields.find("Tags"); tags != fields.end()) options.slicerTags[id] = tags->second;
  if (!withSegments->name.empty()) options.seriesDescription = withSegments->name;
  if (!dicomseg::writeDicomSeg(*withSegments->segmentation, referenceDicom, outPath, options, error)) {
    *error = "'" + segmentationPath + "': " + *error;
    return false;
  }
  return true;
}

}  // namespace fivrs
