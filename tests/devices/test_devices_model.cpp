// DevicesModel: one row per device, status text that follows the device, rows that leave with it.
#include <QColor>
#include <QSignalSpy>
#include <QtTest>

#include "FakeDevices.h"
#include "devices/DevicesModel.h"
#include "devices/KeyboardMouseDevice.h"

using namespace fivrs::devices;
using fivrs::devices::test::makePedal;

class TestDevicesModel : public QObject {
  Q_OBJECT
 private slots:
  void rowsAndColumns() {
    DevicesModel model;
    model.setRefreshInterval(0);
    KeyboardMouseDevice kb;
    auto* pedal = makePedal(nullptr, QStringLiteral("USB pedal"));
    model.addDevice(&kb);
    model.addDevice(pedal);
    model.addDevice(pedal);  // once only
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.columnCount(), int(DevicesModel::ColumnCount));
    QCOMPARE(model.headerData(DevicesModel::StatusColumn, Qt::Horizontal, Qt::DisplayRole).toString(), QStringLiteral("Status"));
    QCOMPARE(model.data(model.index(0, DevicesModel::DeviceColumn), Qt::DisplayRole).toString(), kb.displayName());
    QCOMPARE(model.data(model.index(0, DevicesModel::KindColumn), Qt::DisplayRole).toString(), QStringLiteral("Keyboard"));
    QCOMPARE(model.data(model.index(1, DevicesModel::KindColumn), Qt::DisplayRole).toString(), QStringLiteral("Foot pedal"));
    QCOMPARE(model.data(model.index(1, DevicesModel::StatusColumn), Qt::DisplayRole).toString(), QStringLiteral("Connected"));
    QCOMPARE(model.data(model.index(0, DevicesModel::DetailColumn), Qt::DisplayRole).toString(), QStringLiteral("idle"));
    QVERIFY(!model.data(model.index(5, 0), Qt::DisplayRole).isValid());
    QCOMPARE(model.rowCount(model.index(0, 0)), 0);  // a table, not a tree
    delete pedal;
  }

  void statusFollowsTheDevice() {
    DevicesModel model;
    model.setRefreshInterval(0);
    auto* pedal = makePedal(nullptr, QStringLiteral("USB pedal"));
    model.addDevice(pedal);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    pedal->unplug(QStringLiteral("unplugged"));
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.at(0).at(0).toModelIndex().row(), 0);
    const QModelIndex status = model.index(0, DevicesModel::StatusColumn);
    QCOMPARE(model.data(status, Qt::DisplayRole).toString(), QStringLiteral("Disconnected: unplugged"));
    pedal->fail(QStringLiteral("permission denied"));
    QCOMPARE(model.data(status, Qt::DisplayRole).toString(), QStringLiteral("Error: permission denied"));
    QCOMPARE(model.data(status, Qt::ForegroundRole).value<QColor>(), QColor(0xc6, 0x28, 0x28));
    QVERIFY(model.data(model.index(0, DevicesModel::DetailColumn), Qt::DisplayRole).toString().isEmpty());
    delete pedal;
  }

  void rowsLeaveWithTheirDevices() {
    DevicesModel model;
    auto* a = makePedal(nullptr, QStringLiteral("a"));
    auto* b = makePedal(nullptr, QStringLiteral("b"));
    auto* c = makePedal(nullptr, QStringLiteral("c"));
    model.addDevice(a);
    model.addDevice(b);
    model.addDevice(c);
    QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
    delete b;
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.device(1), c);
    QCOMPARE(model.rowOf(c), 1);
    model.removeDevice(a);
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(removed.count(), 2);
    a->unplug();  // no longer watched: nothing happens
    QCOMPARE(model.rowCount(), 1);
    delete a;
    delete c;
    QCOMPARE(model.rowCount(), 0);
  }

  void detailRefreshes() {
    DevicesModel model;
    model.setRefreshInterval(20);
    auto* pedal = makePedal(&model);
    model.addDevice(pedal);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    QTRY_VERIFY(changed.count() > 1);
    QCOMPARE(changed.last().at(0).toModelIndex().column(), int(DevicesModel::DetailColumn));
  }
};

QTEST_MAIN(TestDevicesModel)
#include "test_devices_model.moc"
