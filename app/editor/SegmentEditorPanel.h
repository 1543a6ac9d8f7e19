#pragma once
// The Segment editor dock, a thin view over SegmentEditorModel (as 3D Slicer's Segment Editor):
// the segments (add, remove, rename in place, colour), the effects (paint and erase with a
// sphere brush in the slice views, threshold with bone presets, islands, margin, smoothing,
// logical operators, fill between slices) with their parameters, the masking rule, progress
// and Cancel for long effects, Undo and Redo, and Save.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QStackedWidget;

namespace fivrs {

class SegmentEditorModel;

class SegmentEditorPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SegmentEditorPanel(SegmentEditorModel* model, QWidget* parent = nullptr);

  SegmentEditorModel* model() const { return model_; }
  QListWidget* segmentList() const { return segments_; }
  QComboBox* effectCombo() const { return effect_; }
  QPushButton* applyButton() const { return apply_; }
  QPushButton* undoButton() const { return undo_; }
  QPushButton* redoButton() const { return redo_; }
  QPushButton* createButton() const { return create_; }
  QLabel* statusLabel() const { return status_; }
  // The parameter fields, by name ("low", "high", "diameter", "margin", "kernel", "min-mm3"),
  // and combos ("preset", "islands", "smoothing", "logical", "other").
  QDoubleSpinBox* number(const QString& name) const;
  QComboBox* choice(const QString& name) const;

  // The current effect in the spelling the model takes ("" for the brush effects).
  QString effectSpec() const;
  // True while Paint or Erase is chosen: the slice views' left button paints.
  bool brushActive() const;

 signals:
  // The brush is chosen or not, with its diameter: MainWindow gives the slice views the tool.
  void brushChanged(bool active, double diameterMm);
  void saveRequested();

 private:
  void refresh();
  void onEffectChanged();
  QWidget* buildParameters();

  SegmentEditorModel* model_;
  QLabel* target_;
  QPushButton* create_;
  QListWidget* segments_;
  QComboBox* effect_;
  QStackedWidget* parameters_;
  QCheckBox* overwrite_;
  QPushButton* apply_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QPushButton* undo_;
  QPushButton* redo_;
  QLabel* status_;
  bool refreshing_ = false;
};

}  // namespace fivrs
