#include "SegmentEditorModel.h"

#include <stdexcept>

#include "editor/BrushEffect.h"
#include "editor/EffectSpec.h"
#include "model/Document.h"

namespace fivrs {

SegmentEditorModel::SegmentEditorModel(Document* document, QObject* parent) : QObject(parent), document_(document) {
  connect(document_, &Document::activeDatasetChanged, this, &SegmentEditorModel::rebuild);
  connect(document_, &Document::segmentationReplaced, this, [this](int index) {
    if (!ownChange_ && index == document_->activeIndex()) rebuild();
  });
  rebuild();
}

SegmentEditorModel::~SegmentEditorModel() {
  runner_.cancel();
  runner_.take();  // joins the worker before the editor it reads goes
}

void SegmentEditorModel::rebuild() {
  if (runner_.running() || pending_) {
    runner_.cancel();
    runner_.take();
    pending_ = false;
  }
  editor_.reset();
  stroke_.clear();
  selected_ = -1;
  const std::shared_ptr<Dataset> d = document_->activeDataset();
  if (d && d->segmentation) {
    // The image the segmentation is drawn on; a seg.nrrd's image is its own label layer.
    std::shared_ptr<const Volume> intensity;
    if (d->image && (d->segmentation->layerCount() == 0 || d->image != d->segmentation->layerPtr(0))) intensity = d->image;
    try {
      editor_ = std::make_unique<editor::SegmentEditor>(d->segmentation, intensity);
    } catch (const std::invalid_argument&) {
      editor_ = std::make_unique<editor::SegmentEditor>(d->segmentation, nullptr);
    }
    if (segmentCount() > 0) selected_ = 0;
  }
  emit changed();
}

QString SegmentEditorModel::notReadyReason() const {
  const std::shared_ptr<Dataset> d = document_->activeDataset();
  if (!d) return tr("Open a data set first (File > Open).");
  if (!d->segmentation) return tr("'%1' has no segmentation yet: create one to start.").arg(QString::fromStdString(d->name));
  return {};
}

bool SegmentEditorModel::createSegmentation(QString* error) {
  const std::shared_ptr<Dataset> d = document_->activeDataset();
  if (!d) {
    *error = notReadyReason();
    return false;
  }
  if (d->segmentation) return true;
  try {
    document_->setSegmentation(document_->activeIndex(), std::make_shared<Segmentation>(d->geometry(), 1));
  } catch (const std::bad_alloc&) {
    *error = tr("Not enough memory for a segmentation of '%1'.").arg(QString::fromStdString(d->name));
    return false;
  }
  return ready();
}

int SegmentEditorModel::segmentCount() const { return editor_ ? int(editor_->segmentation().segments().size()) : 0; }

QString SegmentEditorModel::segmentName(int index) const {
  return index >= 0 && index < segmentCount() ? QString::fromStdString(editor_->segmentation().segments()[index].name) : QString();
}

Color SegmentEditorModel::segmentColor(int index) const {
  return index >= 0 && index < segmentCount() ? editor_->segmentation().segments()[index].color : Color{};
}

void SegmentEditorModel::select(int index) {
  const int s = index >= 0 && index < segmentCount() ? index : -1;
  if (s == selected_) return;
  selected_ = s;
  emit changed();
}

void SegmentEditorModel::editDocument(const std::function<void(editor::SegmentEditor&)>& edit) {
  if (!editor_) return;
  ownChange_ = true;
  document_->editSegmentation(document_->activeIndex(), [&](Segmentation&) { edit(*editor_); });
  ownChange_ = false;
  if (selected_ >= segmentCount()) selected_ = segmentCount() - 1;
  emit changed();
}

int SegmentEditorModel::addSegment(const QString& name) {
  if (!editor_ || running()) return -1;
  int added = -1;
  editDocument([&](editor::SegmentEditor& e) { added = e.addSegment(name.trimmed().toStdString()); });
  select(added);
  return added;
}

void SegmentEditorModel::removeSelected() {
  if (!editor_ || running() || selected_ < 0) return;
  const int index = selected_;
  editDocument([&](editor::SegmentEditor& e) { e.removeSegment(index); });
  select(std::min(index, segmentCount() - 1));
}

void SegmentEditorModel::renameSegment(int index, const QString& name) {
  if (!editor_ || running() || index < 0 || index >= segmentCount() || name.trimmed().isEmpty()) return;
  if (segmentName(index) == name.trimmed()) return;
  editDocument([&](editor::SegmentEditor& e) { e.renameSegment(index, name.trimmed().toStdString()); });
}

void SegmentEditorModel::recolourSegment(int index, const Color& color) {
  if (!editor_ || running() || index < 0 || index >= segmentCount()) return;
  editDocument([&](editor::SegmentEditor& e) { e.recolourSegment(index, color); });
}

editor::OverwriteMode SegmentEditorModel::overwriteMode() const {
  return editor_ ? editor_->overwriteMode() : editor::OverwriteMode::All;
}

void SegmentEditorModel::setOverwriteMode(editor::OverwriteMode mode) {
  if (editor_) editor_->setOverwriteMode(mode);
  emit changed();
}

bool SegmentEditorModel::apply(const QString& spec, QString* error) {
  std::string why;
  const auto effect = editor::parseEffectSpec(spec.toStdString(), &why);
  if (!effect) {
    *error = QString::fromStdString(why);
    return false;
  }
  return start(effect, error);
}

bool SegmentEditorModel::start(std::shared_ptr<const editor::Effect> effect, QString* error) {
  if (!editor_) {
    *error = notReadyReason();
    return false;
  }
  if (running()) {
    *error = tr("An effect is still running: wait for it or cancel it.");
    return false;
  }
  if (selected_ < 0) {
    *error = tr("Select a segment (or add one) first.");
    return false;
  }
  editor::PreparedEdit edit;
  try {
    edit = editor_->prepare(selected_, std::move(effect));
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  pending_ = true;
  // Both callbacks come from the worker: posted here (dropped if this model is gone).
  const bool started = runner_.start(
      std::move(edit),
      [this](double fraction) {
        QMetaObject::invokeMethod(this, [this, fraction] { emit progress(fraction); }, Qt::QueuedConnection);
      },
      [this] { QMetaObject::invokeMethod(this, &SegmentEditorModel::onFinished, Qt::QueuedConnection); });
  if (!started) {
    pending_ = false;
    *error = tr("An effect is still running: wait for it or cancel it.");
    return false;
  }
  emit changed();
  return true;
}

void SegmentEditorModel::onFinished() {
  if (!pending_) return;  // the editor was rebuilt meanwhile: that outcome was dropped
  pending_ = false;
  editor::RunOutcome outcome = runner_.take();
  using Status = editor::RunOutcome::Status;
  if (outcome.status == Status::Done) {
    bool changedAny = false;
    editDocument([&](editor::SegmentEditor& e) { changedAny = e.commit(outcome.edit, outcome.result); });
    emit finished(true, changedAny ? QString::fromStdString(outcome.edit.label) : tr("%1: nothing changed").arg(QString::fromStdString(outcome.edit.label)));
  } else if (outcome.status == Status::Cancelled) {
    emit changed();
    emit finished(false, tr("Cancelled; nothing changed."));
  } else {
    emit changed();
    emit finished(false, QString::fromStdString(outcome.error));
  }
}

void SegmentEditorModel::brushPoint(const Vec3& lps, bool last) {
  stroke_.push_back(lps);
  if (!last) return;
  std::vector<Vec3> points;
  points.swap(stroke_);
  if (!editor_) return;
  if (selected_ < 0 && !erasing_) addSegment();  // painting with nothing selected starts a segment, as Slicer does
  QString error;
  try {
    auto brush = std::make_shared<editor::BrushEffect>(erasing_ ? editor::BrushMode::Erase : editor::BrushMode::Paint,
                                                       std::move(points), brushDiameter_);
    if (!start(brush, &error)) emit finished(false, error);
  } catch (const std::invalid_argument& e) {
    emit finished(false, QString::fromStdString(e.what()));
  }
}

bool SegmentEditorModel::canUndo() const { return editor_ && !running() && editor_->history().canUndo(); }
bool SegmentEditorModel::canRedo() const { return editor_ && !running() && editor_->history().canRedo(); }
QString SegmentEditorModel::undoLabel() const { return editor_ ? QString::fromStdString(editor_->history().undoLabel()) : QString(); }
QString SegmentEditorModel::redoLabel() const { return editor_ ? QString::fromStdString(editor_->history().redoLabel()) : QString(); }

void SegmentEditorModel::undo() {
  if (canUndo()) editDocument([](editor::SegmentEditor& e) { e.undo(); });
}

void SegmentEditorModel::redo() {
  if (canRedo()) editDocument([](editor::SegmentEditor& e) { e.redo(); });
}

}  // namespace fivrs
