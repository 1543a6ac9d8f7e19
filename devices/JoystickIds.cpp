#include "JoystickIds.h"

#include <QFile>
#include <QFileInfo>
#include <array>

namespace fivrs::devices {
namespace {

// Rudder pedals: js axes 0 and 1 are the left and right toe brakes, the rudder comes after them.
constexpr std::array<KnownJoystickPedal, 5> kKnownPedals{{
    {0x06a3, 0x0763, 0, "Saitek Pro Flight Rudder Pedals"},
    {0x06a3, 0x0764, 0, "Saitek Pro Flight Combat Rudder Pedals"},
    {0x06a3, 0x0765, 0, "Saitek Pro Flight Cessna Rudder Pedals"},
    {0x068e, 0x00f2, 0, "CH Products Pro Pedals"},
    {0x044f, 0xb679, 0, "Thrustmaster T.Flight Rudder Pedals"},
}};

QString readLine(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromLocal8Bit(f.readLine(256)).trimmed();
}

uint16_t readHexId(const QString& path) {
  bool ok = false;
  const uint value = readLine(path).toUInt(&ok, 16);
  return ok && value <= 0xffff ? static_cast<uint16_t>(value) : 0;
}

}  // namespace

QString JoystickIdentity::usbIdText() const {
  if (!hasUsbIds()) return QStringLiteral("no USB IDs");
  return QStringLiteral("%1:%2").arg(vendorId, 4, 16, QLatin1Char('0')).arg(productId, 4, 16, QLatin1Char('0'));
}

QString JoystickIdentity::settingsKey() const {
  QString key = hasUsbIds() ? usbIdText().replace(QLatin1Char(':'), QLatin1Char('-'))
                            : (name.isEmpty() ? QFileInfo(node).fileName() : name);
  // QSettings groups are separated by '/' and '\\'; keep a name from splitting the key.
  for (QChar& c : key)
    if (!c.isLetterOrNumber() && c != QLatin1Char('-') && c != QLatin1Char('.')) c = QLatin1Char('_');
  return key;
}

QString JoystickIdentity::describe() const {
  return QStringLiteral("%1 (%2)").arg(name.isEmpty() ? node : name, usbIdText());
}

JoystickIdentity readJoystickIdentity(const QString& sysfsRoot, const QString& nodePath) {
  JoystickIdentity id;
  id.node = nodePath;
  // jsN/device is the input device; its id/ folder has the USB IDs the HID layer passed on.
  const QString dev = QStringLiteral("%1/class/input/%2/device/").arg(sysfsRoot, QFileInfo(nodePath).fileName());
  id.name = readLine(dev + QStringLiteral("name"));
  id.vendorId = readHexId(dev + QStringLiteral("id/vendor"));
  id.productId = readHexId(dev + QStringLiteral("id/product"));
  return id;
}

std::optional<KnownJoystickPedal> findKnownJoystickPedal(uint16_t vendorId, uint16_t productId) {
  for (const KnownJoystickPedal& k : kKnownPedals)
    if (k.vendorId == vendorId && k.productId == productId) return k;
  return std::nullopt;
}

}  // namespace fivrs::devices
