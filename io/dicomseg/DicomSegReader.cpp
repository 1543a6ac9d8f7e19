#include "DicomSegReader.h"

#include <cmath>
#include <cstdlib>

#include "SegFrameTable.h"
#include "io/dicom/DicomTypes.h"
#include "io/dicom/SliceGeometry.h"

namespace fivrs::dicomseg {
namespace {

// Where a frame's first pixel lands on a grid, as a slice index; -1 when the frame is not one of
// the grid's slices. In-plane the frame must start at the grid's (0, 0) within a tenth of a
// voxel; along the normal within a quarter step (the loader regularizes uneven series by up to
// about a hundredth of a step, see SliceGeometry.h).
int sliceOnGrid(const SegFrame& f, int rows, int columns, const ImageGeometry& g) {
  if (columns != g.dims[0] || rows != g.dims[1]) return -1;
  const auto& d = g.direction;
  const double axes[6] = {d[0], d[3], d[6], d[1], d[4], d[7]};
  for (int i = 0; i < 6; ++i)
    if (std::abs(axes[i] - f.orientation[static_cast<std::size_t>(i)]) > 1e-3) return -1;
  if (std::abs(f.pixelSpacing[1] - g.spacing[0]) > 1e-3 * g.spacing[0] ||
      std::abs(f.pixelSpacing[0] - g.spacing[1]) > 1e-3 * g.spacing[1])
    return -1;
  const Vec3 ijk = g.physicalToIndex(f.position);
  for (double v : ijk)
    if (!std::isfinite(v)) return -1;
  const double k = std::round(ijk[2]);
  if (std::abs(ijk[0]) > 0.1 || std::abs(ijk[1]) > 0.1 || std::abs(ijk[2] - k) > 0.25 || k < 0 || k >= g.dims[2]) return -1;
  return static_cast<int>(k);
}

bool allOnGrid(const SegFrameTable& t, const ImageGeometry& g) {
  for (const SegFrame& f : t.frames)
    if (sliceOnGrid(f, t.rows, t.columns, g) < 0) return false;
  return true;
}

// The grid the frames span: one slice per distinct position, ordered and spaced as the series
// loader does it (gaps where whole slices are empty become missing slices).
bool gridFromFrames(const SegFrameTable& t, const std::string& path, ImageGeometry* grid, std::vector<Warning>* warnings) {
  const SegFrame& first = t.frames.front();
  const Vec3 r{first.orientation[0], first.orientation[1], first.orientation[2]};
  const Vec3 c{first.orientation[3], first.orientation[4], first.orientation[5]};
  const Vec3 n{r[1] * c[2] - r[2] * c[1], r[2] * c[0] - r[0] * c[2], r[0] * c[1] - r[1] * c[0]};
  std::vector<dicom::DicomFrame> planes;
  std::vector<double> along;
  for (const SegFrame& f : t.frames) {
    const double a = f.position[0] * n[0] + f.position[1] * n[1] + f.position[2] * n[2];
    bool known = false;
    for (double b : along) known = known || std::abs(a - b) < 0.01;
    if (known) continue;
    along.push_back(a);
    dicom::DicomFrame p;
    p.frameIndex = static_cast<int>(planes.size());
    p.hasPosition = p.hasOrientation = p.hasPixelSpacing = true;
    p.position = f.position;
    p.orientation = f.orientation;
    p.pixelSpacing = f.pixelSpacing;
    planes.push_back(p);
  }
  dicom::DicomFile file;
  file.path = path;
  file.rows = t.rows;
  file.columns = t.columns;
  file.numberOfFrames = static_cast<int>(t.frames.size());
  std::vector<const dicom::DicomFrame*> frames;
  std::vector<const dicom::DicomFile*> files;
  for (const dicom::DicomFrame& p : planes) frames.push_back(&p), files.push_back(&file);
  if (planes.size() == 1) {
    // A single plane: one slice, one voxel of the in-plane spacing thick (no step to measure).
    grid->dims = {t.columns, t.rows, 1};
    grid->spacing = {first.pixelSpacing[1], first.pixelSpacing[0], first.pixelSpacing[0]};
    grid->origin = first.position;
    grid->direction = {r[0], c[0], n[0], r[1], c[1], n[1], r[2], c[2], n[2]};
    return true;
  }
  const dicom::SliceLayout layout = dicom::SliceGeometry::plan(frames, files, true);
  if (layout.plans.empty()) return false;
  std::size_t best = 0;
  for (std::size_t i = 1; i < layout.plans.size(); ++i)
    if (layout.plans[i].slots.size() > layout.plans[best].slots.size()) best = i;
  *grid = layout.plans[best].geometry;
  for (const Warning& w : layout.plans[best].warnings)
    if (w.code != "missing-slices") warnings->push_back(w);  // empty slices are not missing
  return true;
}

// Layer and label per segment: a segment goes on the first layer none of whose voxels it
// covers, with that layer's next free label (at most 255 per layer).
void placeSegments(Segmentation& s, const SegFrameTable& t, const std::vector<int>& slices) {
  const ImageGeometry& g = s.geometry();
  const std::size_t plane = static_cast<std::size_t>(g.dims[0]) * static_cast<std::size_t>(g.dims[1]);
  std::vector<int> nextLabel;
  for (std::size_t si = 0; si < t.segments.size(); ++si) {
    int layer = 0;
    for (;; ++layer) {
      if (layer == s.layerCount()) s.addLayer();
      if (static_cast<int>(nextLabel.size()) <= layer) nextLabel.push_back(1);
      if (nextLabel[static_cast<std::size_t>(layer)] > 255) continue;
      const std::uint8_t* labels = s.layer(layer).data<std::uint8_t>();
      bool clash = false;
      for (std::size_t fi = 0; fi < t.frames.size() && !clash; ++fi) {
        const SegFrame& f = t.frames[fi];
        if (f.segment != static_cast<int>(si) || slices[fi] < 0) continue;
        const std::uint8_t* row = labels + plane * static_cast<std::size_t>(slices[fi]);
        for (std::size_t i = 0; i < plane && !clash; ++i) clash = f.mask[i] && row[i];
      }
      if (!clash) break;
    }
    Segment seg = t.segments[si];
    seg.layer = layer;
    seg.labelValue = nextLabel[static_cast<std::size_t>(layer)]++;
    std::uint8_t* labels = s.layer(layer).data<std::uint8_t>();
    for (std::size_t fi = 0; fi < t.frames.size(); ++fi) {
      const SegFrame& f = t.frames[fi];
      if (f.segment != static_cast<int>(si) || slices[fi] < 0) continue;
      std::uint8_t* row = labels + plane * static_cast<std::size_t>(slices[fi]);
      for (std::size_t i = 0; i < plane; ++i)
        if (f.mask[i]) row[i] = static_cast<std::uint8_t>(seg.labelValue);
    }
    s.segments().push_back(seg);
  }
}

}  // namespace

SegReadResult readDicomSeg(const std::string& path, const ImageGeometry* referenceGrid) {
  SegReadResult r;
  SegFrameTable t;
  if (!readSegFrameTable(path, &t, &r.error)) return r;
  r.seriesUid = t.seriesUid;
  r.studyUid = t.studyUid;
  r.frameOfReferenceUid = t.frameOfReferenceUid;
  r.seriesDescription = t.seriesDescription;
  r.referencedSeriesUids = t.referencedSeriesUids;
  r.warnings = t.warnings;
  for (std::size_t i = 0; i < t.segments.size() && i < t.terms.size(); ++i)
    if (const std::string tags = slicerTagsFromTerms(t.terms[i]); !tags.empty()) r.slicerTags[t.segments[i].id] = tags;
  ImageGeometry grid;
  if (referenceGrid && allOnGrid(t, *referenceGrid)) {
    grid = *referenceGrid;
    r.onReferenceGrid = true;
  } else if (!gridFromFrames(t, path, &grid, &r.warnings)) {
    r.error = "cannot read DICOM SEG '" + path + "': its frames' positions do not form a volume";
    return r;
  }
  std::vector<int> slices;
  int off = 0;
  for (const SegFrame& f : t.frames) {
    slices.push_back(sliceOnGrid(f, t.rows, t.columns, grid));
    off += slices.back() < 0;
  }
  if (off)
    r.warnings.push_back({"truncated", std::to_string(off) + " frame(s) of '" + path +
                                           "' lie off the volume their other frames span and were left out"});
  r.segmentation = std::make_shared<Segmentation>(grid, 1);
  placeSegments(*r.segmentation, t, slices);
  return r;
}

}  // namespace fivrs::dicomseg
