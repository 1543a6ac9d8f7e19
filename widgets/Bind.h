#pragma once
// One-line bindings between Qt widgets and model Properties (core/Property.h), in both
// directions: the widget shows the property and edits it; a change from elsewhere updates the
// widget. The subscription lives on the widget (a child object), so it ends with the widget; the
// widget's edits still need the property alive (models are owned above the views).
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QObject>
#include <QSignalBlocker>
#include <QSlider>
#include <cmath>
#include <utility>

#include "core/Property.h"

namespace fivrs {

// Holds a Property subscription for as long as its parent object lives.
class SubscriptionHolder : public QObject {
 public:
  SubscriptionHolder(QObject* owner, Subscription subscription)
      : QObject(owner), subscription_(std::move(subscription)) {}

 private:
  Subscription subscription_;
};

// Observes `p` for as long as `owner` lives.
template <typename T, typename F> void observeWhileAlive(QObject* owner, Property<T>& p, F&& observer) {
  new SubscriptionHolder(owner, p.observe(std::forward<F>(observer)));
}

inline void bind(QCheckBox* box, Property<bool>& p) {
  box->setChecked(p.get());
  QObject::connect(box, &QCheckBox::toggled, box, [&p](bool on) { p.set(on); });
  observeWhileAlive(box, p, [box](const bool& v) {
    const QSignalBlocker block(box);
    box->setChecked(v);
  });
}

// The slider's integer value is the property times `scale` (0..1 opacity on a 0..100 slider).
inline void bind(QSlider* slider, Property<double>& p, double scale) {
  slider->setValue(static_cast<int>(std::lround(p.get() * scale)));
  QObject::connect(slider, &QSlider::valueChanged, slider, [&p, scale](int v) { p.set(v / scale); });
  observeWhileAlive(slider, p, [slider, scale](const double& v) {
    const QSignalBlocker block(slider);
    slider->setValue(static_cast<int>(std::lround(v * scale)));
  });
}

inline void bind(QDoubleSpinBox* spin, Property<double>& p) {
  spin->setValue(p.get());
  QObject::connect(spin, &QDoubleSpinBox::valueChanged, spin, [&p](double v) { p.set(v); });
  observeWhileAlive(spin, p, [spin](const double& v) {
    const QSignalBlocker block(spin);
    spin->setValue(v);
  });
}

}  // namespace fivrs
