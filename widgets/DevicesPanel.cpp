#include "DevicesPanel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "HapticWorkspaceBox.h"
#include "PedalBox.h"
#include "devices/DevicesModel.h"
#include "devices/InputMixer.h"

namespace fivrs {

DevicesPanel::DevicesPanel(devices::DevicesModel* model, devices::InputMixer* mixer, QWidget* parent)
    : QWidget(parent), mixer_(mixer) {
  setObjectName("devices-panel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  status_ = new QLabel(this);
  status_->setObjectName("devices-status");
  status_->setWordWrap(true);
  layout->addWidget(status_);

  table_ = new QTableView(this);
  table_->setModel(model);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(table_, 1);
  pedals_ = new PedalBox(model, this);
  layout->addWidget(pedals_);
  haptic_ = new QLabel(this);
  haptic_->setObjectName("devices-haptic-status");
  haptic_->setWordWrap(true);
  layout->addWidget(haptic_);
  workspace_ = new HapticWorkspaceBox(model, mixer, this);
  layout->addWidget(workspace_);

  auto* row = new QHBoxLayout;
  drillButton_ = new QPushButton(tr("Drill on"), this);
  drillButton_->setToolTip(tr("Turn the drill on or off (Space); only without a foot pedal"));
  backend_ = new QLabel(this);
  backend_->setObjectName("devices-backend");
  row->addWidget(drillButton_);
  row->addStretch(1);
  row->addWidget(backend_);
  layout->addLayout(row);

  if (mixer_) {
    connect(drillButton_, &QPushButton::clicked, mixer_, &devices::InputMixer::toggleDrill);
    connect(mixer_, &devices::InputMixer::statusMessageChanged, this, &DevicesPanel::refreshDrillState);
    connect(mixer_, &devices::InputMixer::drillOnChanged, this, &DevicesPanel::refreshDrillState);
  }
  refreshDrillState();
}

void DevicesPanel::setBackendText(const QString& text) { backend_->setText(text); }

void DevicesPanel::setMonitor(devices::DeviceMonitor* monitor) { pedals_->setMonitor(monitor); }

void DevicesPanel::setHapticStatus(const QStringList& lines) { haptic_->setText(lines.join(QLatin1Char('\n'))); }

void DevicesPanel::refreshDrillState() {
  if (!mixer_) {
    status_->setText(tr("No drilling session."));
    drillButton_->setEnabled(false);
    return;
  }
  const bool lost = !mixer_->current().commandDeviceConnected;
  status_->setText(mixer_->statusMessage());
  // A lost device is a warning the trainee must not miss.
  status_->setStyleSheet(lost ? QStringLiteral("color: #c62828; font-weight: bold;") : QString());
  drillButton_->setEnabled(!mixer_->pedalAttached());
  drillButton_->setText(mixer_->current().drillOn ? tr("Drill off") : tr("Drill on"));
}

}  // namespace fivrs
