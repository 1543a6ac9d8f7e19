#include "ForcePlot.h"

#include <QChart>
#include <QLineSeries>
#include <QMouseEvent>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace fivrs {

namespace {

// 1, 2 or 5 times a power of ten, about span / ticks: tick labels a person reads at a glance.
double niceStep(double span, int ticks) {
  const double raw = std::max(span, 1e-6) / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

void setNiceRange(QValueAxis* axis, double top, int ticks, const char* unit) {
  const double step = niceStep(top, ticks);
  axis->setRange(0, top);
  axis->setTickInterval(step);
  const int decimals = step >= 1 ? 0 : int(std::ceil(-std::log10(step)));
  axis->setLabelFormat(QStringLiteral("%.%1f %2").arg(decimals).arg(unit));
}

}  // namespace

ForcePlot::ForcePlot(QWidget* parent) : QChartView(parent) {
  auto* chart = new QChart;
  chart->legend()->hide();
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->setBackgroundRoundness(0);
  force_ = new QLineSeries(chart);
  cursor_ = new QLineSeries(chart);
  QPen cursorPen(QColor(220, 60, 40));
  cursorPen.setWidthF(1.5);
  cursor_->setPen(cursorPen);
  chart->addSeries(force_);
  chart->addSeries(cursor_);
  x_ = new QValueAxis(chart);
  y_ = new QValueAxis(chart);
  QFont small = font();
  small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
  // Units in the labels rather than axis titles: a rotated title costs the short plot its labels.
  for (QValueAxis* a : {x_, y_}) {
    a->setLabelsFont(small);
    a->setTickType(QValueAxis::TicksDynamic);
    a->setTickAnchor(0);
  }
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  for (QLineSeries* s : {force_, cursor_}) {
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(140);
  setSeries({}, 1.0);
}

void ForcePlot::setSeries(const std::vector<QPointF>& points, double duration) {
  // One replace() is one redraw; append() per point would redraw a long session thousands of times.
  force_->replace(QList<QPointF>(points.begin(), points.end()));
  double top = 0;
  for (const QPointF& p : points) top = std::max(top, p.y());
  setNiceRange(x_, std::max(duration, 1e-3), 5, "s");
  setNiceRange(y_, top > 0 ? top * 1.1 : 1.0, 3, "N");
  setCursorTime(cursorTime_);
}

void ForcePlot::setCursorTime(double t) {
  cursorTime_ = t;
  cursor_->replace(QList<QPointF>{{t, y_->min()}, {t, y_->max()}});
}

int ForcePlot::pointCount() const { return int(force_->count()); }

void ForcePlot::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && chart()->plotArea().contains(event->position())) {
    const double t = chart()->mapToValue(event->position(), force_).x();
    emit timeClicked(std::clamp(t, x_->min(), x_->max()));
    event->accept();
    return;
  }
  QChartView::mousePressEvent(event);
}

}  // namespace fivrs
