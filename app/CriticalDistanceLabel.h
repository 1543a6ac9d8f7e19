#pragma once
// The nearest critical structure and its distance in a dock's label, in the colour of the ramp
// the headset's HUD uses (render/CriticalDistanceRamp.h).
#include <QColor>
#include <QLabel>

#include "render/CriticalDistanceRamp.h"

namespace fivrs {

inline void showCriticalDistance(QLabel* label, const QString& structure, double distanceMm) {
  const RampColour c = criticalDistanceColour(distanceMm);
  // Darkened a little: the ramp is made for a dark 3D background, a dock is usually light.
  const QColor colour = QColor::fromRgbF(float(c.r * 0.8), float(c.g * 0.8), float(c.b * 0.8));
  label->setText(QString::fromStdString(criticalDistanceText(structure.toStdString(), distanceMm)));
  label->setStyleSheet(QString("color: %1; font-weight: bold").arg(colour.name()));
}

}  // namespace fivrs
