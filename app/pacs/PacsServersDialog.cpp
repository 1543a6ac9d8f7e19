#include "PacsServersDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "PacsModel.h"

namespace fivrs {

namespace {
enum Column { Name, AeTitle, Host, Port, Columns };
}

PacsServersDialog::PacsServersDialog(PacsModel* model, QWidget* parent) : QDialog(parent), model_(model) {
  setWindowTitle(tr("PACS servers"));
  const PacsSettings& s = model->settings();
  table_ = new QTableWidget(0, Columns, this);
  table_->setHorizontalHeaderLabels({tr("Name"), tr("AE title"), tr("Host"), tr("Port")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  for (const PacsServerEntry& e : s.servers) addRow(e);
  if (table_->rowCount() > 0) table_->selectRow(std::clamp(s.current, 0, table_->rowCount() - 1));

  auto* add = new QPushButton(tr("Add"), this);
  auto* remove = new QPushButton(tr("Remove"), this);
  auto* test = new QPushButton(tr("Test"), this);
  test->setToolTip(tr("C-ECHO: does the selected server answer us?"));
  connect(add, &QPushButton::clicked, this, [this] {
    PacsServerEntry e;
    e.name = tr("New server");
    e.server = {"ORTHANC", "localhost", 4242};
    addRow(e);
    table_->selectRow(table_->rowCount() - 1);
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    if (table_->currentRow() >= 0) table_->removeRow(table_->currentRow());
  });
  connect(test, &QPushButton::clicked, this, &PacsServersDialog::testSelected);
  auto* rowButtons = new QHBoxLayout;
  rowButtons->addWidget(add);
  rowButtons->addWidget(remove);
  rowButtons->addStretch(1);
  rowButtons->addWidget(test);

  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  connect(model_, &PacsModel::echoFinished, this, [this](bool ok, const QString& message) {
    status_->setText((ok ? QStringLiteral("\u2714 ") : QStringLiteral("\u2716 ")) + message);
  });

  aeTitle_ = new QLineEdit(s.aeTitle, this);
  aeTitle_->setMaxLength(16);
  port_ = new QSpinBox(this);
  port_->setRange(1, 65535);
  port_->setValue(s.storagePort);
  port_->setToolTip(tr("Where a PACS sends what we ask for with C-MOVE, and where scanners push to"));
  timeout_ = new QSpinBox(this);
  timeout_->setRange(1, 600);
  timeout_->setSuffix(tr(" s"));
  timeout_->setValue(s.timeoutSeconds);
  pushes_ = new QCheckBox(tr("Accept studies pushed to this workstation (C-STORE) while it runs"), this);
  pushes_->setChecked(s.receivePushes);
  storeFolder_ = new QLineEdit(s.effectiveStoreFolder(), this);
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Local DICOM store"), storeFolder_->text());
    if (!d.isEmpty()) storeFolder_->setText(d);
  });
  auto* storeRow = new QHBoxLayout;
  storeRow->addWidget(storeFolder_, 1);
  storeRow->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Our AE title"), aeTitle_);
  form->addRow(tr("Our port"), port_);
  form->addRow(tr("Timeout"), timeout_);
  form->addRow(QString(), pushes_);
  form->addRow(tr("Local store"), storeRow);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &PacsServersDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_, 1);
  layout->addLayout(rowButtons);
  layout->addWidget(status_);
  layout->addLayout(form);
  layout->addWidget(buttons);
  resize(620, 460);
}

void PacsServersDialog::addRow(const PacsServerEntry& e) {
  const int row = table_->rowCount();
  table_->insertRow(row);
  table_->setItem(row, Name, new QTableWidgetItem(e.name));
  table_->setItem(row, AeTitle, new QTableWidgetItem(QString::fromStdString(e.server.aeTitle)));
  table_->setItem(row, Host, new QTableWidgetItem(QString::fromStdString(e.server.host)));
  table_->setItem(row, Port, new QTableWidgetItem(QString::number(e.server.port)));
}

PacsSettings PacsServersDialog::edited() const {
  PacsSettings s = model_->settings();
  s.servers.clear();
  for (int r = 0; r < table_->rowCount(); ++r) {
    PacsServerEntry e;
    auto text = [&](int c) { return table_->item(r, c) ? table_->item(r, c)->text().trimmed() : QString(); };
    e.name = text(Name);
    e.server.aeTitle = text(AeTitle).toStdString();
    e.server.host = text(Host).toStdString();
    bool ok = false;
    const int port = text(Port).toInt(&ok);
    e.server.port = ok && port > 0 && port <= 65535 ? static_cast<uint16_t>(port) : 0;
    s.servers.push_back(e);
  }
  s.current = std::max(0, table_->currentRow());
  s.aeTitle = aeTitle_->text().trimmed();
  s.storagePort = port_->value();
  s.timeoutSeconds = timeout_->value();
  s.receivePushes = pushes_->isChecked();
  s.storeFolder = storeFolder_->text() == PacsSettings::defaultStoreFolder() ? QString() : storeFolder_->text();
  return s;
}

void PacsServersDialog::testSelected() {
  const PacsSettings s = edited();
  const int row = table_->currentRow();
  if (row < 0 || row >= static_cast<int>(s.servers.size())) {
    status_->setText(tr("Select a server to test"));
    return;
  }
  if (const QString why = s.problem(); !why.isEmpty()) {
    status_->setText(QStringLiteral("\u2716 ") + why);
    return;
  }
  status_->setText(tr("Testing %1...").arg(QString::fromStdString(s.servers[row].server.text())));
  model_->echo(s.servers[row].server);
}

void PacsServersDialog::accept() {
  const PacsSettings s = edited();
  if (const QString why = s.problem(); !why.isEmpty()) {
    status_->setText(QStringLiteral("\u2716 ") + why);
    return;
  }
  model_->setSettings(s);
  QSettings settings;
  s.save(settings);
  QDialog::accept();
}

}  // namespace fivrs
