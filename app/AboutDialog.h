#pragma once
#include <QDialog>

namespace fivrs {
// Help > About: what this build is and which library versions it runs on.
class AboutDialog : public QDialog {
  Q_OBJECT
 public:
  explicit AboutDialog(QWidget* parent = nullptr);
  static QString versionsText();
};
}  // namespace fivrs
