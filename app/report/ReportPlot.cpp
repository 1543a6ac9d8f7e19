#include "ReportPlot.h"

#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace fivrs::report {

double niceStep(double lo, double hi, int ticks) {
  const double span = hi - lo;
  if (!(span > 0) || ticks < 1) return 1.0;
  const double raw = span / ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10.0 * magnitude;
}

namespace {
QString number(double v, double step) {
  const int decimals = step >= 1 ? 0 : std::min(3, int(std::ceil(-std::log10(step))));
  return QString::number(v, 'f', decimals);
}
}  // namespace

void drawSeries(QPainter& p, const QRectF& area, const Series& s, const PlotStyle& style) {
  p.save();
  const QFontMetricsF fm(p.font());
  const double lineH = fm.height();
  p.drawText(QRectF(area.left(), area.top(), area.width(), lineH), Qt::AlignLeft | Qt::AlignVCenter,
             QString::fromStdString(s.title) + (s.unit.empty() ? "" : " (" + QString::fromStdString(s.unit) + ")"));
  const QRectF plot(area.left() + fm.horizontalAdvance("00000.0") + 4, area.top() + 1.4 * lineH,
                    area.width() - fm.horizontalAdvance("00000.0") - 8, area.height() - 2.9 * lineH);
  p.setPen(QPen(Qt::black, 0));
  p.drawRect(plot);
  if (s.time.empty()) {
    p.drawText(plot, Qt::AlignCenter, "no data in this recording");
    p.restore();
    return;
  }
  double t0 = s.time.front(), t1 = s.time.back();
  if (t1 <= t0) t1 = t0 + 1.0;
  double v0 = *std::min_element(s.value.begin(), s.value.end());
  double v1 = *std::max_element(s.value.begin(), s.value.end());
  if (style.markLine) {
    v0 = std::min(v0, *style.markLine);
    v1 = std::max(v1, *style.markLine);
  }
  v0 = std::min(v0, 0.0);
  if (v1 <= v0) v1 = v0 + 1.0;
  const double vStep = niceStep(v0, v1, 4), tStep = niceStep(t0, t1, 6);
  v0 = std::floor(v0 / vStep) * vStep;
  v1 = std::ceil(v1 / vStep) * vStep;
  auto x = [&](double t) { return plot.left() + (t - t0) / (t1 - t0) * plot.width(); };
  auto y = [&](double v) { return plot.bottom() - (v - v0) / (v1 - v0) * plot.height(); };

  p.setPen(QPen(QColor(200, 200, 200), 0));
  for (double v = v0; v <= v1 + vStep / 2; v += vStep) {
    p.drawLine(QPointF(plot.left(), y(v)), QPointF(plot.right(), y(v)));
    p.save();
    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), y(v) - lineH / 2, plot.left() - area.left() - 4, lineH),
               Qt::AlignRight | Qt::AlignVCenter, number(v, vStep));
    p.restore();
  }
  p.setPen(Qt::black);
  for (double t = std::ceil(t0 / tStep) * tStep; t <= t1 + tStep / 100; t += tStep)
    p.drawText(QRectF(x(t) - 40, plot.bottom() + 2, 80, lineH), Qt::AlignHCenter | Qt::AlignTop, number(t, tStep));
  p.drawText(QRectF(plot.left(), plot.bottom() + lineH, plot.width(), lineH), Qt::AlignHCenter, "time (s)");

  if (style.markLine) {
    p.setPen(QPen(QColor(200, 30, 30), 0, Qt::DashLine));
    p.drawLine(QPointF(plot.left(), y(*style.markLine)), QPointF(plot.right(), y(*style.markLine)));
  }
  QPainterPath path;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    const QPointF q(x(s.time[i]), y(s.value[i]));
    if (i == 0) path.moveTo(q);
    else path.lineTo(q);
  }
  p.setClipRect(plot);
  p.setPen(QPen(style.curve, std::max(1.0, plot.height() / 300.0)));
  p.drawPath(path);
  p.restore();
}

}  // namespace fivrs::report
