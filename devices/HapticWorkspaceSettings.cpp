#include "HapticWorkspaceSettings.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>

namespace fivrs::devices {
namespace {

QJsonArray toArray(const double* v, int n) {
  QJsonArray a;
  for (int i = 0; i < n; ++i) a.append(v[i]);
  return a;
}

bool readNumbers(const QJsonObject& json, const char* field, double* out, int n, QString* error) {
  const QJsonValue v = json.value(QLatin1String(field));
  if (v.isUndefined()) return true;
  const QJsonArray a = v.toArray();
  bool ok = v.isArray() && a.size() == n;
  for (int i = 0; ok && i < n; ++i) ok = a[i].isDouble() && std::isfinite(a[i].toDouble());
  if (!ok) {
    if (error) *error = QObject::tr("haptic workspace: \"%1\" must be an array of %2 finite numbers.").arg(QLatin1String(field)).arg(n);
    return false;
  }
  for (int i = 0; i < n; ++i) out[i] = a[i].toDouble();
  return true;
}

}  // namespace

QJsonObject HapticWorkspaceSettings::toJson() const {
  QJsonObject j;
  j[QStringLiteral("scale")] = mapping.scale;
  j[QStringLiteral("offset_mm")] = toArray(mapping.offsetMm.data(), 3);
  j[QStringLiteral("rotation_xyzw")] = toArray(mapping.rotation.data(), 4);
  j[QStringLiteral("absolute_offset")] = absoluteOffset;
  return j;
}

bool HapticWorkspaceSettings::fromJson(const QJsonObject& json, const HapticWorkspaceSettings& fallback,
                                       HapticWorkspaceSettings* out, QString* error) {
  HapticWorkspaceSettings s = fallback;
  if (const QJsonValue v = json.value(QLatin1String("scale")); !v.isUndefined()) {
    if (!v.isDouble() || !std::isfinite(v.toDouble()) || !(v.toDouble() > 0)) {
      if (error) *error = QObject::tr("haptic workspace: \"scale\" must be a positive number (1 maps a millimetre of the stylus to a millimetre of the anatomy).");
      return false;
    }
    s.mapping.scale = v.toDouble();
  }
  if (!readNumbers(json, "offset_mm", s.mapping.offsetMm.data(), 3, error)) return false;
  if (!readNumbers(json, "rotation_xyzw", s.mapping.rotation.data(), 4, error)) return false;
  if (const QJsonValue v = json.value(QLatin1String("absolute_offset")); !v.isUndefined()) {
    if (!v.isBool()) {
      if (error) *error = QObject::tr("haptic workspace: \"absolute_offset\" must be true or false.");
      return false;
    }
    s.absoluteOffset = v.toBool();
  }
  if (!s.mapping.isValid()) {
    if (error) *error = QObject::tr("haptic workspace: \"rotation_xyzw\" must be a quaternion that is not zero.");
    return false;
  }
  if (out) *out = s;
  return true;
}

QString HapticWorkspaceSettings::settingsKey(const QString& deviceKey) {
  return QStringLiteral("devices/haptic/%1/workspace").arg(deviceKey);
}

HapticWorkspaceSettings HapticWorkspaceSettings::load(QSettings& settings, const QString& deviceKey,
                                                      const HapticWorkspaceSettings& fallback, QString* error) {
  const QString key = settingsKey(deviceKey);
  const QVariant stored = settings.value(key);
  if (!stored.isValid()) return fallback;
  QJsonParseError parse{};
  const QJsonDocument doc = QJsonDocument::fromJson(stored.toString().toUtf8(), &parse);
  if (!doc.isObject()) {
    if (error) *error = QObject::tr("The saved haptic workspace (%1 in %2) is not a JSON object (%3); the default mapping is used.")
                            .arg(key, settings.fileName(), parse.errorString());
    return fallback;
  }
  HapticWorkspaceSettings out;
  QString why;
  if (!fromJson(doc.object(), fallback, &out, &why)) {
    if (error) *error = QObject::tr("The saved %1 (%2 in %3) is wrong: %4 The default mapping is used.")
                            .arg(why.section(QLatin1Char(':'), 0, 0), key, settings.fileName(), why.section(QLatin1Char(':'), 1).trimmed());
    return fallback;
  }
  return out;
}

void HapticWorkspaceSettings::save(QSettings& settings, const QString& deviceKey) const {
  settings.setValue(settingsKey(deviceKey), QString::fromUtf8(QJsonDocument(toJson()).toJson(QJsonDocument::Compact)));
}

}  // namespace fivrs::devices
