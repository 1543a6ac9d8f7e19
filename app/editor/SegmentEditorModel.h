#pragma once
// The Segment editor dock's logic, without widgets (tests drive it headless): the editor
// (editor/SegmentEditor) on the Document's active data set, the selected segment, effects run on
// a worker thread with progress and cancel, the brush strokes the slice views send, undo and
// redo. Every change reaches the data set through Document::editSegmentation, which tells the
// views; the model follows the Document when another data set is shown or its segmentation is
// replaced from elsewhere.
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "core/Volume.h"
#include "editor/EffectRunner.h"
#include "editor/SegmentEditor.h"

namespace fivrs {

class Document;

class SegmentEditorModel : public QObject {
  Q_OBJECT
 public:
  explicit SegmentEditorModel(Document* document, QObject* parent = nullptr);
  ~SegmentEditorModel() override;

  Document* document() const { return document_; }
  // An editor exists for the active data set (it has a segmentation); else why not.
  bool ready() const { return editor_ != nullptr; }
  QString notReadyReason() const;
  // For a data set without segmentation (a CT): an empty one on its grid, then ready().
  bool createSegmentation(QString* error);
  // The image effects read (threshold): null when the data set's image is its label map.
  bool hasIntensity() const { return editor_ && editor_->intensity(); }

  int segmentCount() const;
  QString segmentName(int index) const;
  Color segmentColor(int index) const;
  int selected() const { return selected_; }
  void select(int index);
  int addSegment(const QString& name = {});
  void removeSelected();
  void renameSegment(int index, const QString& name);
  void recolourSegment(int index, const Color& color);

  editor::OverwriteMode overwriteMode() const;
  void setOverwriteMode(editor::OverwriteMode mode);

  // Runs an effect (editor/EffectSpec spelling, as fivrs-cli edit takes it: "threshold:226:3071",
  // "margin:1.5", ...) on the selected segment in the background -> progress, finished. False with
  // *error when it cannot start (no segment, bad spelling, one already running, no image).
  bool apply(const QString& spec, QString* error);
  // The same for an effect built by the panel (split islands and copy have no CLI spelling).
  bool applyEffect(std::shared_ptr<const editor::Effect> effect, QString* error) { return start(std::move(effect), error); }
  bool running() const { return runner_.running() || pending_; }
  void cancel() { runner_.cancel(); }

  // The brush: a stroke of points (LPS) from the slice views, painted or erased on release.
  double brushDiameterMm() const { return brushDiameter_; }
  void setBrushDiameterMm(double mm) { brushDiameter_ = mm; }
  bool erasing() const { return erasing_; }
  void setErasing(bool erase) { erasing_ = erase; }
  void brushPoint(const Vec3& lps, bool last);

  bool canUndo() const;
  bool canRedo() const;
  QString undoLabel() const;
  QString redoLabel() const;
  void undo();
  void redo();

 signals:
  void changed();                     // segments, selection, undo state, readiness
  void progress(double fraction);
  void finished(bool ok, const QString& message);

 private:
  void rebuild();  // a new editor for the active data set
  bool start(std::shared_ptr<const editor::Effect> effect, QString* error);
  void onFinished();
  void editDocument(const std::function<void(editor::SegmentEditor&)>& edit);

  Document* document_;
  std::unique_ptr<editor::SegmentEditor> editor_;
  editor::EffectRunner runner_;
  int selected_ = -1;
  bool pending_ = false;      // finished posted, not committed yet
  bool ownChange_ = false;    // our own edit: the Document's signal is not a replacement
  double brushDiameter_ = 3.0;
  bool erasing_ = false;
  std::vector<Vec3> stroke_;
};

}  // namespace fivrs
