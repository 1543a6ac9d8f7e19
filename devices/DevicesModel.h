#pragma once
// The devices dock's table: one row per input device (device, kind, status, detail). Status
// rows change on the device's own signal; the detail column (pedal depth, clutch) is refreshed
// a few times a second rather than on every poll.
#include <QAbstractTableModel>
#include <QList>
#include <QPointer>
#include <QTimer>

#include "InputDevice.h"

namespace fivrs::devices {

class DevicesModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { DeviceColumn, KindColumn, StatusColumn, DetailColumn, ColumnCount };

  explicit DevicesModel(QObject* parent = nullptr);

  void addDevice(InputDevice* device);  // not owned; a destroyed device leaves the table
  void removeDevice(InputDevice* device);
  InputDevice* device(int row) const;
  int rowOf(const InputDevice* device) const;
  // Detail refresh period; 0 stops it (tests).
  void setRefreshInterval(int ms);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  static QString statusText(const InputDevice& device);

 private:
  void removeRow(int row);

  QList<QPointer<InputDevice>> devices_;
  QList<const QObject*> keys_;  // QPointer is null by the time destroyed() arrives
  QTimer refresh_;
};

}  // namespace fivrs::devices
