#include "SourceSeries.h"

#include <cmath>
#include <sstream>

#include "io/dicom/DicomLibraries.h"
#include "io/dicom/DicomScanner.h"
#include "io/dicom/SeriesGrouper.h"
#include "io/dicom/SliceGeometry.h"

namespace fivrs::dicomseg {
namespace {

std::string dimsText(const ImageGeometry& g) {
  return std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) + "x" + std::to_string(g.dims[2]);
}

// Why two grids differ, for the refusal message; empty when they match. The tolerances are those
// of ImageGeometry::sameGrid (relative 1e-4 on spacing and direction), with 0.01 mm on the
// origin as the loader uses for slice positions.
std::string gridDifference(const ImageGeometry& a, const ImageGeometry& b) {
  std::ostringstream why;
  if (a.dims != b.dims) why << "dims " << dimsText(a) << " vs " << dimsText(b);
  else {
    for (int i = 0; i < 3; ++i)
      if (std::abs(a.spacing[i] - b.spacing[i]) > 1e-4 * std::max(1.0, std::abs(b.spacing[i]))) {
        why << "spacing " << a.spacing[0] << " " << a.spacing[1] << " " << a.spacing[2] << " mm vs "
            << b.spacing[0] << " " << b.spacing[1] << " " << b.spacing[2] << " mm";
        return why.str();
      }
    for (int i = 0; i < 3; ++i)
      if (std::abs(a.origin[i] - b.origin[i]) > 0.01) {
        why << "origin " << a.origin[0] << " " << a.origin[1] << " " << a.origin[2] << " vs " << b.origin[0]
            << " " << b.origin[1] << " " << b.origin[2] << " (LPS mm)";
        return why.str();
      }
    for (int i = 0; i < 9; ++i)
      if (std::abs(a.direction[i] - b.direction[i]) > 1e-4) {
        why << "directions differ";
        return why.str();
      }
  }
  return why.str();
}

// Whether `part` has the spacing and directions of `whole`, starts on one of its voxels and
// lies inside it: a crop of it.
bool isCropOf(const ImageGeometry& part, const ImageGeometry& whole) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(part.spacing[i] - whole.spacing[i]) > 1e-4 * std::max(1.0, std::abs(whole.spacing[i]))) return false;
  for (int i = 0; i < 9; ++i)
    if (std::abs(part.direction[i] - whole.direction[i]) > 1e-4) return false;
  const Vec3 at = whole.physicalToIndex(part.origin);
  for (int a = 0; a < 3; ++a) {
    const double lo = std::round(at[a]);
    if (!std::isfinite(at[a]) || std::abs(at[a] - lo) > 0.01 || lo < 0 || lo + part.dims[a] > whole.dims[a]) return false;
  }
  return true;
}

}  // namespace

bool readSourceSeries(const std::string& path, std::vector<SourceSeries>* out, std::string* error) {
  using namespace fivrs::dicom;
  initDicomLibraries();
  std::vector<std::string> paths;
  if (!DicomScanner::collectFiles(path, &paths, error)) return false;
  const std::vector<DicomFile> files = DicomScanner::readHeaders(paths, 2);
  const Grouping grouping = SeriesGrouper::group(files);
  for (const FrameGroup& g : grouping.groups) {
    std::vector<const DicomFrame*> frames;
    std::vector<const DicomFile*> frameFiles;
    for (const FrameRef& r : g.frames) {
      frameFiles.push_back(&files[static_cast<std::size_t>(r.file)]);
      frames.push_back(&frameFiles.back()->frames[static_cast<std::size_t>(r.frame)]);
    }
    const SliceLayout layout = SliceGeometry::plan(frames, frameFiles, g.positioned);
    for (const SlicePlan& plan : layout.plans) {
      SourceSeries s;
      s.grid = plan.geometry;
      s.slices.resize(plan.slots.size());
      for (std::size_t k = 0; k < plan.slots.size(); ++k) {
        const int slot = plan.slots[k];
        if (slot < 0) continue;
        const DicomFile& f = *frameFiles[static_cast<std::size_t>(slot)];
        const DicomFrame& fr = *frames[static_cast<std::size_t>(slot)];
        SourceSlice& sl = s.slices[k];
        sl.present = true;
        sl.file = f.path;
        sl.sopClassUid = f.sopClassUid;
        sl.sopInstanceUid = f.sopInstanceUid;
        sl.frame = fr.frameIndex;
        sl.framesInFile = f.numberOfFrames;
        sl.position = fr.hasPosition ? fr.position : s.grid.indexToPhysical({0, 0, double(k)});
        if (s.firstFile.empty()) {
          s.firstFile = f.path;
          s.seriesUid = f.seriesUid;
          s.studyUid = f.studyUid;
          s.frameOfReferenceUid = f.frameOfReferenceUid;
        }
      }
      if (!s.firstFile.empty()) out->push_back(std::move(s));
    }
  }
  if (out->empty()) {
    std::string why = grouping.rejected.empty() ? std::string("no DICOM image series") : grouping.rejected.front().reason;
    *error = "'" + path + "' holds no image series a segmentation can refer to (" + why +
             "); name the folder or a file of the series the segmentation was made on";
    return false;
  }
  return true;
}

const SourceSeries* pickSeriesOnGrid(const std::vector<SourceSeries>& candidates, const ImageGeometry& grid,
                                     const std::string& path, bool* cropped, std::string* error) {
  *cropped = false;
  for (const SourceSeries& s : candidates)
    if (gridDifference(grid, s.grid).empty()) return &s;
  for (const SourceSeries& s : candidates)
    if (isCropOf(grid, s.grid)) return *cropped = true, &s;
  std::string why;
  std::size_t listed = 0;
  for (const SourceSeries& s : candidates) {
    const std::string d = gridDifference(grid, s.grid);
    // A folder of many series would make the message unreadable: the first three say enough.
    if (listed++ < 3) why += (why.empty() ? "" : "; ") + std::string("series ") + s.seriesUid + ": " + d;
  }
  if (listed > 3) why += "; and " + std::to_string(listed - 3) + " more series";
  *error = "the segmentation is not on the grid of the DICOM series in '" + path + "', nor a crop of it (segmentation vs series: " +
           why + "); a DICOM SEG must have the voxels of its series: resample the segmentation onto that series first";
  return nullptr;
}

}  // namespace fivrs::dicomseg
