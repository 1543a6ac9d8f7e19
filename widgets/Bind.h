#pragma once
// One-line bindings between Qt widgets and model Properties (core/Property.h), in both
// directions: the widget shows the property and edits it; a change from elsewhere updates the
// widget. The property must outlive the widget (models are owned above the views).
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QPointer>
#include <QSignalBlocker>
#include <QSlider>
#include <cmath>

#include "core/Property.h"

namespace fivrs {

inline void bind(QCheckBox* box, Property<bool>& p) {
  box->setChecked(p.get());
  QObject::connect(box, &QCheckBox::toggled, box, [&p](bool on) { p.set(on); });
  p.observe([w = QPointer<QCheckBox>(box)](const bool& v) {
    if (!w) return;
    const QSignalBlocker block(w);
    w->setChecked(v);
  });
}

// The slider's integer value is the property times `scale` (0..1 opacity on a 0..100 slider).
inline void bind(QSlider* slider, Property<double>& p, double scale) {
  slider->setValue(static_cast<int>(std::lround(p.get() * scale)));
  QObject::connect(slider, &QSlider::valueChanged, slider, [&p, scale](int v) { p.set(v / scale); });
  p.observe([w = QPointer<QSlider>(slider), scale](const double& v) {
    if (!w) return;
    const QSignalBlocker block(w);
    w->setValue(static_cast<int>(std::lround(v * scale)));
  });
}

inline void bind(QDoubleSpinBox* spin, Property<double>& p) {
  spin->setValue(p.get());
  QObject::connect(spin, &QDoubleSpinBox::valueChanged, spin, [&p](double v) { p.set(v); });
  p.observe([w = QPointer<QDoubleSpinBox>(spin)](const double& v) {
    if (!w) return;
    const QSignalBlocker block(w);
    w->setValue(v);
  });
}

}  // namespace fivrs
