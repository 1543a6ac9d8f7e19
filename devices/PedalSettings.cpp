#include "PedalSettings.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <cstdlib>

namespace fivrs::devices {
namespace {

constexpr int kAxisMax = 63;  // the kernel's joystick axes: ABS_CNT (64)

// An integer field within [lo, hi], or an error sentence naming it.
bool readInt(const QJsonObject& json, const char* field, int lo, int hi, int* out, QString* error) {
  const QJsonValue v = json.value(QLatin1String(field));
  const double d = v.toDouble(std::nan(""));
  if (!v.isDouble() || !std::isfinite(d) || d != std::floor(d) || d < lo || d > hi) {
    *error = QObject::tr("\"%1\" must be a whole number from %2 to %3").arg(QLatin1String(field)).arg(lo).arg(hi);
    return false;
  }
  *out = static_cast<int>(d);
  return true;
}

}  // namespace

QString PedalCalibration::problem() const {
  if (axis < 0 || axis > kAxisMax) return QObject::tr("Axis %1 does not exist: a joystick has axes 0 to %2.").arg(axis).arg(kAxisMax);
  const int travel = std::abs(range.rawPressed - range.rawReleased);
  if (travel < kMinTravel)
    return QObject::tr("Axis %1 moved only %2 of 65535 between rest and full press (at least %3 is needed): "
                       "capture the rest with the foot off, then press the pedal fully and capture again.")
        .arg(axis).arg(travel).arg(kMinTravel);
  return {};
}

std::unique_ptr<QSettings> PedalSettings::openShared() {
  return std::make_unique<QSettings>(QCoreApplication::organizationName(), QStringLiteral("Devices"));
}

QString PedalSettings::useKey(const QString& key) { return QStringLiteral("devices/pedals/%1/use_as_pedal").arg(key); }

QString PedalSettings::calibrationKey(const QString& key) {
  return QStringLiteral("devices/pedals/%1/calibration").arg(key);
}

bool PedalSettings::useAsPedal(const QString& key) const { return settings_.value(useKey(key), false).toBool(); }

void PedalSettings::setUseAsPedal(const QString& key, bool use) {
  if (use) settings_.setValue(useKey(key), true);
  else settings_.remove(useKey(key));
  settings_.sync();
}

std::optional<PedalCalibration> PedalSettings::calibration(const QString& key, QString* error) const {
  const QString k = calibrationKey(key);
  const QVariant stored = settings_.value(k);
  if (!stored.isValid()) return std::nullopt;
  auto fail = [&](const QString& why) -> std::optional<PedalCalibration> {
    if (error)
      *error = QObject::tr("The saved pedal calibration (%1 in %2) is wrong: %3. The pedal is used uncalibrated; "
                           "calibrate it again in the Devices dock.").arg(k, settings_.fileName(), why);
    return std::nullopt;
  };
  QJsonParseError parse{};
  const QJsonDocument doc = QJsonDocument::fromJson(stored.toString().toUtf8(), &parse);
  if (!doc.isObject()) return fail(QObject::tr("it is not a JSON object (%1)").arg(parse.errorString()));
  PedalCalibration c;
  QString why;
  if (!readInt(doc.object(), "axis", 0, kAxisMax, &c.axis, &why) ||
      !readInt(doc.object(), "rest", -32768, 32767, &c.range.rawReleased, &why) ||
      !readInt(doc.object(), "press", -32768, 32767, &c.range.rawPressed, &why))
    return fail(why);
  if (const QString p = c.problem(); !p.isEmpty()) return fail(p.chopped(1));
  return c;
}

void PedalSettings::setCalibration(const QString& key, const PedalCalibration& c) {
  QJsonObject j;
  j[QStringLiteral("axis")] = c.axis;
  j[QStringLiteral("rest")] = c.range.rawReleased;
  j[QStringLiteral("press")] = c.range.rawPressed;
  settings_.setValue(calibrationKey(key), QString::fromUtf8(QJsonDocument(j).toJson(QJsonDocument::Compact)));
  settings_.sync();
}

JoystickMapping PedalSettings::apply(const QString& key, JoystickMapping mapping, QString* error) const {
  if (const std::optional<PedalCalibration> c = calibration(key, error)) {
    mapping.speedAxis = c->axis;
    mapping.calibration = c->range;
  }
  return mapping;
}

}  // namespace fivrs::devices
