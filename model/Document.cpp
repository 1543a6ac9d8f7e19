#include "Document.h"

#include <algorithm>
#include <cmath>

namespace fivrs {

namespace {
const std::vector<std::size_t> kNoCounts;

// A default window for a new data set: CT gets a bone window (the workstation is for the
// temporal bone), anything else the 1st..99th percentile of its intensities.
WindowLevel defaultWindowFor(const Dataset& d) {
  if (d.modality == "CT") return kCtWindowPresets[1].value;
  auto [lo, hi] = d.image->range();
  if (d.image->voxelCount() > 0) {
    std::vector<double> sample;
    const std::size_t n = d.image->voxelCount();
    const std::size_t step = std::max<std::size_t>(1, n / 100000);
    for (std::size_t v = 0; v < n; v += step) sample.push_back(d.image->valueAt(v));
    std::sort(sample.begin(), sample.end());
    lo = sample[sample.size() / 100];
    hi = sample[sample.size() * 99 / 100];
  }
  const double w = std::max(hi - lo, 1.0);
  return {w, lo + w / 2.0};
}
}  // namespace

Document::Document(QObject* parent) : QObject(parent) {}
Document::~Document() = default;

std::shared_ptr<Dataset> Document::dataset(int index) const {
  if (index < 0 || index >= datasetCount()) return nullptr;
  return datasets_[static_cast<std::size_t>(index)].dataset;
}

int Document::addDataset(std::shared_ptr<Dataset> dataset) {
  if (!dataset || !dataset->image) return -1;
  Entry e;
  if (dataset->segmentation) e.voxelCounts = dataset->segmentation->voxelCounts();
  e.dataset = std::move(dataset);
  datasets_.push_back(std::move(e));
  emit datasetsChanged();
  setActiveIndex(datasetCount() - 1);
  return datasetCount() - 1;
}

void Document::closeDataset(int index) {
  if (index < 0 || index >= datasetCount()) return;
  datasets_.erase(datasets_.begin() + index);
  const int previous = active_;
  if (active_ >= datasetCount()) active_ = datasetCount() - 1;
  else if (index < active_) --active_;
  emit datasetsChanged();
  if (index == previous || active_ != previous) {
    if (auto d = activeDataset()) resetViewStateFor(*d);
    emit activeDatasetChanged();
  }
}

void Document::setSegmentation(int index, std::shared_ptr<Segmentation> segmentation) {
  if (index < 0 || index >= datasetCount()) return;
  Entry& e = datasets_[static_cast<std::size_t>(index)];
  e.dataset->segmentation = std::move(segmentation);
  e.voxelCounts = e.dataset->segmentation ? e.dataset->segmentation->voxelCounts() : std::vector<std::size_t>{};
  emit segmentationReplaced(index);
}

void Document::setSegmentation(int index, std::shared_ptr<Segmentation> segmentation, std::vector<Warning> warnings) {
  if (index < 0 || index >= datasetCount()) return;
  datasets_[static_cast<std::size_t>(index)].dataset->warnings = std::move(warnings);
  setSegmentation(index, std::move(segmentation));
}

void Document::editSegmentation(int index, const std::function<void(Segmentation&)>& edit) {
  if (index < 0 || index >= datasetCount()) return;
  Entry& e = datasets_[static_cast<std::size_t>(index)];
  if (!e.dataset->segmentation) return;
  edit(*e.dataset->segmentation);
  e.voxelCounts = e.dataset->segmentation->voxelCounts();
  emit segmentationReplaced(index);
}

void Document::setOccupancy(const std::shared_ptr<Dataset>& dataset, std::shared_ptr<Volume> occupancy) {
  if (!dataset) return;
  dataset->occupancy = std::move(occupancy);
  if (dataset == activeDataset()) notifyVoxelsChanged(dataset->geometry().wholeBox());
}

void Document::editOccupancy(const std::shared_ptr<Dataset>& dataset, const std::function<VoxelBox(Volume&)>& edit) {
  if (!dataset || !dataset->occupancy) return;
  const VoxelBox box = edit(*dataset->occupancy);
  if (dataset == activeDataset()) notifyVoxelsChanged(box);
}

void Document::setActiveIndex(int index) {
  if (index < -1 || index >= datasetCount() || index == active_) return;
  active_ = index;
  if (auto d = activeDataset()) resetViewStateFor(*d);
  emit activeDatasetChanged();
}

void Document::resetViewStateFor(const Dataset& d) {
  crosshair.set(d.geometry().center());
  sliceDisplay.windowLevel.set(defaultWindowFor(d));
}

const std::vector<std::size_t>& Document::segmentVoxelCounts(int datasetIndex) const {
  if (datasetIndex < 0 || datasetIndex >= datasetCount()) return kNoCounts;
  return datasets_[static_cast<std::size_t>(datasetIndex)].voxelCounts;
}

int Document::segmentCount() const {
  auto d = activeDataset();
  return d && d->segmentation ? static_cast<int>(d->segmentation->segments().size()) : 0;
}

const Segment* Document::segment(int index) const {
  auto d = activeDataset();
  if (!d || !d->segmentation || index < 0 || index >= segmentCount()) return nullptr;
  return &d->segmentation->segments()[static_cast<std::size_t>(index)];
}

Segment* Document::mutableSegment(int index) { return const_cast<Segment*>(segment(index)); }

template <typename F> void Document::editSegment(int index, F&& edit) {
  Segment* s = mutableSegment(index);
  if (s && edit(*s)) emit segmentChanged(index);
}

void Document::setSegmentName(int segment, const std::string& name) {
  editSegment(segment, [&](Segment& s) {
    if (name.empty() || s.name == name) return false;
    s.name = name;
    return true;
  });
}

void Document::setSegmentColor(int segment, const Color& color) {
  editSegment(segment, [&](Segment& s) {
    if (s.color == color) return false;
    s.color = color;
    return true;
  });
}

void Document::setSegmentVisible2D(int segment, bool visible) {
  editSegment(segment, [&](Segment& s) { return std::exchange(s.visible2D, visible) != visible; });
}

void Document::setSegmentVisible3D(int segment, bool visible) {
  editSegment(segment, [&](Segment& s) { return std::exchange(s.visible3D, visible) != visible; });
}

void Document::setSegmentOpacity(int segment, double opacity) {
  const double o = std::clamp(opacity, 0.0, 1.0);
  editSegment(segment, [&](Segment& s) { return std::exchange(s.opacity, o) != o; });
}

void Document::setSegmentCritical(int segment, bool critical) {
  editSegment(segment, [&](Segment& s) { return std::exchange(s.critical, critical) != critical; });
}

void Document::setSegmentMaterial(int segment, TissueMaterial material) {
  editSegment(segment, [&](Segment& s) {
    if (s.material == material) return false;
    setTissueMaterial(s, material);
    return true;
  });
}

}  // namespace fivrs
