#include "AboutDialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>
#include <vtkVersion.h>

namespace fivrs {

QString AboutDialog::versionsText() {
  auto orUnknown = [](const char* v) { return QString(v).isEmpty() ? QString("not found at build time") : QString(v); };
  return QString("Qt %1<br>VTK %2<br>ITK %3<br>DCMTK %4<br>HDF5 %5")
      .arg(qVersion(), vtkVersion::GetVTKVersion(), orUnknown(FIVRS_ITK_VERSION),
           orUnknown(FIVRS_DCMTK_VERSION), orUnknown(FIVRS_HDF5_VERSION));
}

AboutDialog::AboutDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("About FIVRS Workstation"));
  auto* layout = new QVBoxLayout(this);
  auto* text = new QLabel(tr("<h3>FIVRS Workstation %1</h3>"
                             "<p>Review, plan and train skull-base drilling on patient scans.</p>"
                             "<p>Built with:<br>%2</p>")
                              .arg(FIVRS_VERSION, versionsText()),
                          this);
  text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(text);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

}  // namespace fivrs
