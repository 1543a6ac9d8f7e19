#pragma once
// A haptic device's workspace mapping as the lab sets it up, saved per device kind (QSettings
// value "devices/haptic/<key>/workspace", a JSON object) so a Touch and a Force Dimension device
// each keep theirs. JSON: {"scale": 1.0, "offset_mm": [x, y, z], "rotation_xyzw": [x, y, z, w],
// "absolute_offset": false}. With absolute_offset false (the default) the offset is re-computed
// when the device attaches, so the drill starts where the session placed it; true keeps the saved
// offset (a phantom fixed on the table in a known place).
#include <QJsonObject>
#include <QSettings>
#include <QString>

#include "HapticWorkspace.h"

namespace fivrs::devices {

struct HapticWorkspaceSettings {
  HapticWorkspace mapping;
  bool absoluteOffset = false;

  QJsonObject toJson() const;
  // Missing fields keep `fallback`'s; a wrong one is an error sentence naming the field.
  static bool fromJson(const QJsonObject& json, const HapticWorkspaceSettings& fallback,
                       HapticWorkspaceSettings* out, QString* error);

  // The saved settings for `deviceKey` (e.g. "openhaptics"), or `fallback` when nothing valid is
  // saved (*error then says what was wrong with what was there, if anything).
  static HapticWorkspaceSettings load(QSettings& settings, const QString& deviceKey,
                                      const HapticWorkspaceSettings& fallback, QString* error = nullptr);
  void save(QSettings& settings, const QString& deviceKey) const;
  static QString settingsKey(const QString& deviceKey);
};

}  // namespace fivrs::devices
