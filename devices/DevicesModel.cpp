#include "DevicesModel.h"

#include <QColor>

namespace fivrs::devices {

DevicesModel::DevicesModel(QObject* parent) : QAbstractTableModel(parent) {
  connect(&refresh_, &QTimer::timeout, this, [this] {
    if (!devices_.isEmpty()) emit dataChanged(index(0, DetailColumn), index(rowCount() - 1, DetailColumn));
  });
  refresh_.start(250);
}

void DevicesModel::setRefreshInterval(int ms) {
  if (ms <= 0) refresh_.stop();
  else refresh_.start(ms);
}

void DevicesModel::addDevice(InputDevice* device) {
  if (!device || rowOf(device) >= 0) return;
  const int row = static_cast<int>(devices_.size());
  beginInsertRows({}, row, row);
  devices_.append(device);
  keys_.append(device);
  endInsertRows();
  connect(device, &InputDevice::connectionChanged, this, [this, device] {
    const int r = rowOf(device);
    if (r >= 0) emit dataChanged(index(r, 0), index(r, ColumnCount - 1));
  });
  connect(device, &QObject::destroyed, this, [this](QObject* gone) {
    const int r = static_cast<int>(keys_.indexOf(gone));
    if (r >= 0) removeRow(r);
  });
}

void DevicesModel::removeDevice(InputDevice* device) {
  const int r = rowOf(device);
  if (r < 0) return;
  device->disconnect(this);
  removeRow(r);
}

void DevicesModel::removeRow(int row) {
  beginRemoveRows({}, row, row);
  devices_.removeAt(row);
  keys_.removeAt(row);
  endRemoveRows();
}

InputDevice* DevicesModel::device(int row) const {
  return row >= 0 && row < devices_.size() ? devices_[row].data() : nullptr;
}

int DevicesModel::rowOf(const InputDevice* device) const { return static_cast<int>(keys_.indexOf(device)); }

int DevicesModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(devices_.size());
}

int DevicesModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QString DevicesModel::statusText(const InputDevice& d) {
  const QString state = QString::fromUtf8(connectionStateName(d.connectionState()));
  return d.statusMessage().isEmpty() ? state : QStringLiteral("%1: %2").arg(state, d.statusMessage());
}

QVariant DevicesModel::data(const QModelIndex& index, int role) const {
  const InputDevice* d = index.isValid() ? device(index.row()) : nullptr;
  if (!d) return {};
  if (role == Qt::DisplayRole || role == Qt::ToolTipRole) {
    switch (index.column()) {
      case DeviceColumn: return role == Qt::ToolTipRole ? d->id() : d->displayName();
      case KindColumn: return QString::fromUtf8(deviceKindName(d->kind()));
      case StatusColumn: return statusText(*d);
      case DetailColumn: return d->isConnected() ? d->detail() : QString();
      default: return {};
    }
  }
  if (role == Qt::ForegroundRole && index.column() == StatusColumn) {
    switch (d->connectionState()) {
      case ConnectionState::Connected: return QColor(0x2e, 0x7d, 0x32);
      case ConnectionState::Disconnected: return QColor(0x75, 0x75, 0x75);
      case ConnectionState::Error: return QColor(0xc6, 0x28, 0x28);
    }
  }
  return {};
}

QVariant DevicesModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case DeviceColumn: return tr("Device");
    case KindColumn: return tr("Kind");
    case StatusColumn: return tr("Status");
    case DetailColumn: return tr("Detail");
    default: return {};
  }
}

}  // namespace fivrs::devices
