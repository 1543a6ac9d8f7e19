#include "DicomSegLoading.h"

#include <algorithm>
#include <filesystem>

#include "core/SegmentationResampler.h"
#include "io/dicom/DicomReader.h"
#include "io/dicom/DicomScanner.h"
#include "io/dicomseg/DicomSegReader.h"
#include "io/dicomseg/SegFrameTable.h"
#include "io/nrrd/SegNrrdStorage.h"

namespace fivrs {
namespace {

namespace fs = std::filesystem;

// The segments' DICOM codes as Slicer's terminology tags, so saving as seg.nrrd keeps them.
void keepTerminology(const std::shared_ptr<Segmentation>& segmentation, const dicomseg::SegReadResult& seg) {
  if (!segmentation || seg.slicerTags.empty()) return;
  SegNrrdMetadata metadata;
  for (const auto& [id, tags] : seg.slicerTags) metadata.segmentFields[id]["Tags"] = tags;
  attachSegNrrdMetadata(segmentation, std::move(metadata));
}

std::shared_ptr<Dataset> segDataset(const std::string& path, const dicomseg::SegReadResult& seg) {
  auto d = std::make_shared<Dataset>();
  d->id = seg.seriesUid.empty() ? fs::path(path).filename().string() : seg.seriesUid;
  d->name = seg.seriesDescription.empty() ? "DICOM SEG" : seg.seriesDescription;
  d->description = "DICOM SEG with " + std::to_string(seg.segmentation->segments().size()) + " segment(s)";
  d->modality = "SEG";
  d->sourcePath = path;
  d->format = "dicom";
  // As for a seg.nrrd, the image is the first label layer itself (one buffer).
  d->image = seg.segmentation->layerPtr(0);
  d->segmentation = seg.segmentation;
  d->warnings = seg.warnings;
  keepTerminology(d->segmentation, seg);
  return d;
}

// The loaded series a SEG refers to ("<uid>" or a part "<uid>#n" of it), or null.
std::shared_ptr<Dataset> referencedSeries(const LoadResult& r, const std::vector<std::string>& uids) {
  for (const auto& d : r.datasets)
    for (const std::string& uid : uids)
      if (!uid.empty() && d->modality != "SEG" && (d->id == uid || d->id.rfind(uid + "#", 0) == 0)) return d;
  return nullptr;
}

// Puts one SEG found in a folder onto its series, or beside them when its series is absent.
// *segSeries gets the SEG's own series UID (the image reader lists that series as rejected).
void attachSeg(LoadResult& r, const std::string& segPath, std::vector<std::string>* segSeries) {
  dicomseg::SegReadResult probe = dicomseg::readDicomSeg(segPath);
  if (!probe.segmentation) {
    r.rejected.push_back({fs::path(segPath).filename().string(), 1, probe.error});
    return;
  }
  segSeries->push_back(probe.seriesUid);
  std::shared_ptr<Dataset> series = referencedSeries(r, probe.referencedSeriesUids);
  if (!series) {
    r.datasets.push_back(segDataset(segPath, probe));
    return;
  }
  // Read again on the series' grid: frames that lie on it are placed exactly, without
  // resampling (an uneven series is regularized by the loader, see SliceGeometry.h).
  dicomseg::SegReadResult onGrid = dicomseg::readDicomSeg(segPath, &series->geometry());
  if (!onGrid.segmentation) onGrid = std::move(probe);
  for (const Warning& w : onGrid.warnings) series->warnings.push_back(w);
  if (series->segmentation) {
    series->warnings.push_back({"segmentation-ignored", "DICOM SEG '" + segPath + "' was not attached: '" +
                                                            series->name + "' already has the segmentation of another SEG"});
    return;
  }
  if (onGrid.onReferenceGrid) {
    series->segmentation = onGrid.segmentation;
    keepTerminology(series->segmentation, onGrid);
    return;
  }
  Dataset source = *segDataset(segPath, onGrid);
  std::string error;
  if (!attachSegmentation(*series, source, &error))
    r.rejected.push_back({fs::path(segPath).filename().string(), 1, error});
  else
    keepTerminology(series->segmentation, onGrid);
}

// Whether the image reader's rejection is about one of the SEGs (by series, or by file when it
// could not read one as an image).
bool aboutSegs(const RejectedInput& rejected, const std::vector<std::string>& paths, const std::vector<std::string>& series) {
  if (std::find(series.begin(), series.end(), rejected.id) != series.end()) return true;
  for (const std::string& p : paths)
    if (rejected.reason.find(p) != std::string::npos) return true;
  return false;
}

}  // namespace

bool isDicomSegPath(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && dicomseg::isDicomSegFile(path);
}

LoadResult readDicomWithSegmentations(const std::string& path, const LoadOptions& options) {
  if (isDicomSegPath(path)) {
    LoadResult r;
    r.path = path;
    r.format = "dicom";
    const dicomseg::SegReadResult seg = dicomseg::readDicomSeg(path);
    if (!seg.segmentation) r.error = seg.error + "; check the file or export it again";
    else r.datasets.push_back(segDataset(path, seg));
    return r;
  }
  std::vector<std::string> segPaths;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<std::string> files;
    std::string ignored;  // readDicom reports an unlistable folder itself
    if (dicom::DicomScanner::collectFiles(path, &files, &ignored))
      for (const std::string& f : files)
        if (dicomseg::isDicomSegFile(f)) segPaths.push_back(f);
  }
  LoadResult r = readDicom(path, options);
  if (segPaths.empty()) return r;
  const bool onlySegs = !r.error.empty() && r.datasets.empty();
  if (onlySegs) r.error.clear();
  std::vector<std::string> segSeries;
  const std::size_t imageRejections = r.rejected.size();
  for (const std::string& s : segPaths) attachSeg(r, s, &segSeries);
  // The image reader lists the SEGs as objects that are not images; they were read here instead.
  r.rejected.erase(std::remove_if(r.rejected.begin(), r.rejected.begin() + static_cast<std::ptrdiff_t>(imageRejections),
                                  [&](const RejectedInput& x) { return aboutSegs(x, segPaths, segSeries); }),
                   r.rejected.begin() + static_cast<std::ptrdiff_t>(imageRejections));
  if (r.datasets.empty() && r.error.empty())
    r.error = "no loadable image volume or DICOM SEG in '" + path + "'; pick a folder that holds DICOM images";
  return r;
}

}  // namespace fivrs
