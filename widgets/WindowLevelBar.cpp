#include "WindowLevelBar.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPointer>
#include <QSignalBlocker>

#include "model/Document.h"

namespace fivrs {

WindowLevelBar::WindowLevelBar(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  presets_ = new QComboBox(this);
  presets_->addItem(tr("Window preset..."));
  for (const WindowPreset& p : kCtWindowPresets) presets_->addItem(tr(p.name));
  window_ = new QDoubleSpinBox(this);
  level_ = new QDoubleSpinBox(this);
  for (QDoubleSpinBox* s : {window_, level_}) {
    s->setDecimals(0);
    s->setSingleStep(10);
    s->setKeyboardTracking(false);
  }
  window_->setRange(1, 100000);
  level_->setRange(-100000, 100000);
  window_->setToolTip(tr("Window width (right-drag left/right in a slice view)"));
  level_->setToolTip(tr("Window level (right-drag up/down in a slice view)"));
  layout->addWidget(new QLabel(tr("W"), this));
  layout->addWidget(window_);
  layout->addWidget(new QLabel(tr("L"), this));
  layout->addWidget(level_);
  layout->addWidget(presets_);

  Property<WindowLevel>& wl = document_->sliceDisplay.windowLevel;
  connect(presets_, &QComboBox::activated, this, [this, &wl](int i) {
    if (i > 0) wl.set(kCtWindowPresets[i - 1].value);
    const QSignalBlocker block(presets_);
    presets_->setCurrentIndex(0);
  });
  connect(window_, &QDoubleSpinBox::valueChanged, this, [&wl](double w) { wl.set({w, wl.get().level}); });
  connect(level_, &QDoubleSpinBox::valueChanged, this, [&wl](double l) { wl.set({wl.get().window, l}); });
  subscription_ = wl.observe([this](const WindowLevel&) { showValue(); });
  showValue();
}

void WindowLevelBar::showValue() {
  const WindowLevel v = document_->sliceDisplay.windowLevel.get();
  const QSignalBlocker b1(window_), b2(level_);
  window_->setValue(v.window);
  level_->setValue(v.level);
}

}  // namespace fivrs
