#include "SegmentEditor.h"

#include <array>
#include <stdexcept>

namespace fivrs::editor {

namespace {

// Colours for new segments, cycled: distinct hues that read on grey CT slices (no greys).
constexpr std::array<Color, 8> kPalette{{{0.50, 0.68, 0.50},
                                         {0.94, 0.84, 0.57},
                                         {0.69, 0.48, 0.39},
                                         {0.43, 0.72, 0.82},
                                         {0.85, 0.40, 0.35},
                                         {0.56, 0.47, 0.78},
                                         {0.90, 0.58, 0.20},
                                         {0.35, 0.55, 0.85}}};

}  // namespace

EffectResult PreparedEdit::run(const Progress& progress) const {
  EffectInput input{segment, intensity.get(), other ? &*other : nullptr};
  return effect->apply(input, progress);
}

SegmentEditor::SegmentEditor(std::shared_ptr<Segmentation> segmentation, std::shared_ptr<const Volume> intensity,
                             std::size_t historyBytes)
    : segmentation_(std::move(segmentation)), intensity_(std::move(intensity)), history_(historyBytes) {
  if (!segmentation_) throw std::invalid_argument("the segment editor needs a segmentation");
  // A new segment needs a layer to live on (a Segmentation may be built with none).
  if (segmentation_->layerCount() == 0) segmentation_->addLayer();
  if (intensity_ && !intensity_->geometry().sameGrid(segmentation_->geometry()))
    throw std::invalid_argument("the image and the segmentation are not on the same grid");
}

int SegmentEditor::findSegment(const std::string& nameOrId) const {
  const auto& segs = segmentation_->segments();
  for (std::size_t i = 0; i < segs.size(); ++i)
    if (segs[i].name == nameOrId) return static_cast<int>(i);
  return indexOfId(nameOrId);
}

int SegmentEditor::indexOfId(const std::string& id) const {
  const auto& segs = segmentation_->segments();
  for (std::size_t i = 0; i < segs.size(); ++i)
    if (segs[i].id == id) return static_cast<int>(i);
  return -1;
}

TableState SegmentEditor::table() const { return {segmentation_->segments(), segmentation_->layerCount()}; }

int SegmentEditor::addSegmentTo(EditStep& step, const std::string& name, std::optional<Color> color) {
  Segmentation& s = *segmentation_;
  Segment seg;
  for (int n = 1;; ++n) {
    seg.id = "Segment_" + std::to_string(n);
    if (indexOfId(seg.id) < 0) break;
  }
  seg.name = name.empty() ? seg.id : name;
  seg.color = color ? *color : kPalette[s.segments().size() % kPalette.size()];
  applyTissueDefaults(seg);
  // A label is free on a layer when no segment names it and no voxel carries it (an orphan label
  // in the data would otherwise become part of the new segment).
  seg.labelValue = 0;
  for (int l = 0; l < s.layerCount() && seg.labelValue == 0; ++l) {
    std::array<bool, 256> used{};
    used[0] = true;
    for (const Segment& other : s.segments())
      if (other.layer == l && other.labelValue > 0 && other.labelValue < 256) used[other.labelValue] = true;
    const uint8_t* d = s.layer(l).data<uint8_t>();
    for (std::size_t n = 0, count = s.layer(l).voxelCount(); n < count; ++n) used[d[n]] = true;
    for (int v = 1; v < 256 && seg.labelValue == 0; ++v)
      if (!used[v]) {
        seg.labelValue = v;
        seg.layer = l;
      }
  }
  if (seg.labelValue == 0) {
    s.addLayer();
    seg.layer = s.layerCount() - 1;
    seg.labelValue = 1;
  }
  s.segments().push_back(seg);
  step.tableChanged = true;
  return static_cast<int>(s.segments().size()) - 1;
}

int SegmentEditor::addSegment(const std::string& name, std::optional<Color> color) {
  EditStep step;
  step.tableBefore = table();
  const int index = addSegmentTo(step, name, color);
  step.tableAfter = table();
  step.label = "add segment " + segmentation_->segments()[static_cast<std::size_t>(index)].name;
  history_.push(std::move(step));
  return index;
}

void SegmentEditor::removeSegment(int index) {
  const BinaryMask empty(segmentation_->geometry());
  EditStep step;
  step.tableBefore = table();
  step.label = "remove segment " + segmentation_->segments().at(static_cast<std::size_t>(index)).name;
  step.patches = writeSegmentMask(*segmentation_, index, empty, OverwriteMode::All);
  segmentation_->segments().erase(segmentation_->segments().begin() + index);
  step.tableChanged = true;
  step.tableAfter = table();
  history_.push(std::move(step));
}

void SegmentEditor::renameSegment(int index, const std::string& name) {
  if (name.empty()) throw std::invalid_argument("a segment needs a name");
  EditStep step;
  step.tableBefore = table();
  Segment& seg = segmentation_->segments().at(static_cast<std::size_t>(index));
  step.label = "rename " + seg.name + " to " + name;
  seg.name = name;
  step.tableChanged = true;
  step.tableAfter = table();
  history_.push(std::move(step));
}

void SegmentEditor::recolourSegment(int index, const Color& color) {
  EditStep step;
  step.tableBefore = table();
  Segment& seg = segmentation_->segments().at(static_cast<std::size_t>(index));
  step.label = "recolour " + seg.name;
  seg.color = color;
  step.tableChanged = true;
  step.tableAfter = table();
  history_.push(std::move(step));
}

PreparedEdit SegmentEditor::prepare(int segmentIndex, std::shared_ptr<const Effect> effect) const {
  if (!effect) throw std::invalid_argument("no effect to apply");
  const auto& segs = segmentation_->segments();
  if (segmentIndex < 0 || segmentIndex >= static_cast<int>(segs.size()))
    throw std::invalid_argument("there is no segment number " + std::to_string(segmentIndex) + " to edit");
  if (effect->needsIntensity() && !intensity_)
    throw std::invalid_argument(effect->describe() + " needs the image the segmentation is drawn on");
  const Segment& seg = segs[static_cast<std::size_t>(segmentIndex)];
  PreparedEdit edit;
  edit.segmentId = seg.id;
  edit.label = effect->describe() + " on " + seg.name;
  edit.effect = std::move(effect);
  edit.segment = segmentMask(*segmentation_, segmentIndex);
  edit.intensity = intensity_;
  const std::string other = edit.effect->otherSegmentName();
  if (!other.empty()) {
    const int o = findSegment(other);
    if (o < 0) throw std::invalid_argument("there is no segment named '" + other + "'");
    edit.other = segmentMask(*segmentation_, o);
  }
  return edit;
}

bool SegmentEditor::commit(const PreparedEdit& edit, const EffectResult& result) {
  const int index = indexOfId(edit.segmentId);
  if (index < 0) throw std::invalid_argument("segment '" + edit.segmentId + "' was removed while it was being edited");
  EditStep step;
  step.label = edit.label;
  step.tableBefore = table();
  step.patches = writeSegmentMask(*segmentation_, index, result.segment, overwrite_);
  const Segment edited = segmentation_->segments()[static_cast<std::size_t>(index)];
  for (std::size_t n = 0; n < result.newSegments.size(); ++n) {
    const int added = addSegmentTo(step, edited.name + " " + std::to_string(n + 2), std::nullopt);
    auto more = writeSegmentMask(*segmentation_, added, result.newSegments[n], overwrite_);
    for (auto& p : more) step.patches.push_back(std::move(p));
  }
  step.tableAfter = table();
  if (step.empty()) return false;
  history_.push(std::move(step));
  return true;
}

bool SegmentEditor::apply(int segmentIndex, std::shared_ptr<const Effect> effect, const Progress& progress) {
  const PreparedEdit edit = prepare(segmentIndex, std::move(effect));
  return commit(edit, edit.run(progress));
}

}  // namespace fivrs::editor
