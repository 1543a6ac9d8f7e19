#pragma once
// What the workstation has open: data sets, the active one, the linked crosshair and the slice
// display settings. Views and panels observe it; none of it knows about widgets, so it is
// tested without a window.
#include <QObject>
#include <functional>
#include <memory>
#include <vector>

#include "core/Dataset.h"
#include "core/Property.h"
#include "core/SliceDisplaySettings.h"

namespace fivrs {

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  int datasetCount() const { return static_cast<int>(datasets_.size()); }
  std::shared_ptr<Dataset> dataset(int index) const;
  int activeIndex() const { return active_; }
  std::shared_ptr<Dataset> activeDataset() const { return dataset(active_); }

  // Adds and activates a data set; returns its index. Counts its segment voxels once.
  int addDataset(std::shared_ptr<Dataset> dataset);
  void closeDataset(int index);
  // Gives data set `index` another segmentation (one on its grid: see SegmentationResampler),
  // and, when given, the warnings that come with it (a resampled segmentation says so).
  void setSegmentation(int index, std::shared_ptr<Segmentation> segmentation);
  void setSegmentation(int index, std::shared_ptr<Segmentation> segmentation, std::vector<Warning> warnings);
  // Runs `edit` on data set `index`'s segmentation in place (the segment editor's commits, undo
  // and redo), then recounts its voxels and tells the views (segmentationReplaced).
  void editSegmentation(int index, const std::function<void(Segmentation&)>& edit);

  // Drilling and replay carve through these: the occupancy the views draw (null: none). Each
  // tells the views what changed when `dataset` is the active one; `dataset` must be one of this
  // document's or about to be added.
  void setOccupancy(const std::shared_ptr<Dataset>& dataset, std::shared_ptr<Volume> occupancy);
  // Runs `edit` on the data set's occupancy; it returns the box it wrote.
  void editOccupancy(const std::shared_ptr<Dataset>& dataset, const std::function<VoxelBox(Volume&)>& edit);
  void setActiveIndex(int index);

  // Voxels per segment of a data set (segments() order), counted when it was added.
  const std::vector<std::size_t>& segmentVoxelCounts(int datasetIndex) const;

  // Segment edits on the active data set. Each emits segmentChanged once when something changed.
  void setSegmentName(int segment, const std::string& name);
  void setSegmentColor(int segment, const Color& color);
  void setSegmentVisible2D(int segment, bool visible);
  void setSegmentVisible3D(int segment, bool visible);
  void setSegmentOpacity(int segment, double opacity);
  void setSegmentCritical(int segment, bool critical);
  // Sets the tissue and, with it, the material's hardness and critical flag (core/Segment.h).
  void setSegmentMaterial(int segment, TissueMaterial material);
  // Whoever changed voxels of the active data set (drilling, replay) says where.
  void notifyVoxelsChanged(const VoxelBox& box) { if (!box.empty()) emit voxelsChanged(box); }
  int segmentCount() const;
  const Segment* segment(int index) const;

  // The linked crosshair in LPS mm: slice views show the slices through it; the 3D view marks it.
  Property<Vec3> crosshair;
  SliceDisplaySettings sliceDisplay;

 signals:
  void datasetsChanged();        // added, closed
  void activeDatasetChanged();   // another data set is shown (or none)
  void segmentationReplaced(int datasetIndex);  // its whole segment table and labels changed
  void segmentChanged(int segment);  // an edit of one segment of the active data set
  // Voxels of the active data set changed inside box (labels, image or occupancy): views update
  // only that box.
  void voxelsChanged(const fivrs::VoxelBox& box);

 private:
  Segment* mutableSegment(int index);
  template <typename F> void editSegment(int index, F&& edit);
  void resetViewStateFor(const Dataset& dataset);

  struct Entry {
    std::shared_ptr<Dataset> dataset;
    std::vector<std::size_t> voxelCounts;
  };
  std::vector<Entry> datasets_;
  int active_ = -1;
};

}  // namespace fivrs
