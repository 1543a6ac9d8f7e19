#pragma once
// Window/level controls for the slice views: CT presets plus window and level spin boxes, bound
// to the document's SliceDisplaySettings::windowLevel.
#include <QWidget>
#include "core/Property.h"

class QComboBox;
class QDoubleSpinBox;

namespace fivrs {

class Document;

class WindowLevelBar : public QWidget {
  Q_OBJECT
 public:
  explicit WindowLevelBar(Document* document, QWidget* parent = nullptr);

 private:
  void showValue();
  Document* document_;
  QComboBox* presets_;
  QDoubleSpinBox* window_;
  QDoubleSpinBox* level_;
  Subscription subscription_;  // last: ends before the widgets it updates
};

}  // namespace fivrs
