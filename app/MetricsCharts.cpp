#include "MetricsCharts.h"

#include <QBarSet>
#include <QChart>
#include <QHorizontalBarSeries>
#include <QBarCategoryAxis>
#include <QLineSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "sim/metrics/MotionAnalysis.h"

namespace fivrs::metrics_charts {

namespace {

// Removes what an earlier fill put in, axes included (removeAllSeries leaves the axes).
void reset(QChart* chart) {
  chart->removeAllSeries();
  for (QAbstractAxis* axis : chart->axes()) {
    chart->removeAxis(axis);
    delete axis;
  }
}

QValueAxis* valueAxis(const QString& title) {
  auto* axis = new QValueAxis;
  axis->setTitleText(title);
  axis->setLabelFormat("%g");
  return axis;
}

}  // namespace

QList<QPointF> envelope(const std::vector<double>& t, std::size_t n,
                        const std::function<double(std::size_t)>& value, int buckets) {
  QList<QPointF> out;
  n = std::min(n, t.size());
  if (n == 0 || buckets < 1) return out;
  const std::size_t per = std::max<std::size_t>(1, (n + std::size_t(buckets) - 1) / std::size_t(buckets));
  for (std::size_t start = 0; start < n; start += per) {
    const std::size_t end = std::min(n, start + per);
    std::size_t lo = start, hi = start;
    for (std::size_t i = start; i < end; ++i) {
      if (value(i) < value(lo)) lo = i;
      if (value(i) > value(hi)) hi = i;
    }
    const std::size_t first = std::min(lo, hi), second = std::max(lo, hi);
    out.append(QPointF(t[first], value(first)));
    if (second != first) out.append(QPointF(t[second], value(second)));
  }
  return out;
}

MetricsSession makeSession(const QString& label, const sim::SessionMetrics& metrics,
                           const sim::MetricsInput& input, const QColor& colour) {
  MetricsSession s;
  s.label = label;
  s.metrics = metrics;
  s.colour = colour;
  const std::size_t forces = std::min(input.forceTime.size(), input.force.size());
  s.force = envelope(input.forceTime, forces, [&](std::size_t i) {
    const auto& f = input.force[i];
    return std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  });
  const auto speed = sim::motion::speedOverTime(input.poseTime, input.drillPosition,
                                                sim::MetricsOptions{}.filterStepS);
  std::vector<double> speedTime(speed.size());
  for (std::size_t i = 0; i < speed.size(); ++i) speedTime[i] = speed[i].t;
  s.speed = envelope(speedTime, speed.size(), [&](std::size_t i) { return speed[i].value; });
  return s;
}

QColor sessionColour(int n) {
  // Okabe-Ito: distinguishable with the common colour-vision deficiencies.
  static const QColor palette[] = {QColor(0, 114, 178), QColor(230, 159, 0), QColor(0, 158, 115),
                                   QColor(204, 121, 167), QColor(86, 180, 233), QColor(213, 94, 0),
                                   QColor(240, 228, 66), QColor(120, 120, 120)};
  return palette[std::size_t(n) % (sizeof palette / sizeof palette[0])];
}

void applyTheme(QChart* chart, bool dark) {
  chart->setTheme(dark ? QChart::ChartThemeDark : QChart::ChartThemeLight);
  chart->setBackgroundRoundness(0);
  chart->setMargins(QMargins(4, 4, 4, 4));
  chart->legend()->setAlignment(Qt::AlignBottom);
}

void fillTimeChart(QChart* chart, const std::vector<MetricsSession>& sessions, TimeSeries which) {
  reset(chart);
  const bool force = which == TimeSeries::Force;
  chart->setTitle(force ? QObject::tr("Force over time") : QObject::tr("Drill speed over time"));
  auto* x = valueAxis(QObject::tr("time (s)"));
  auto* y = valueAxis(force ? QObject::tr("force (N)") : QObject::tr("speed (mm/s)"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  double xMax = 0, yMax = 0;
  for (const auto& s : sessions) {
    auto* line = new QLineSeries;
    line->setName(s.label);
    const QList<QPointF>& points = force ? s.force : s.speed;
    line->replace(points);  // one call: appending point by point redraws each time
    for (const QPointF& p : points) {
      xMax = std::max(xMax, p.x());
      yMax = std::max(yMax, p.y());
    }
    QPen pen(s.colour);
    pen.setWidthF(1.2);
    line->setPen(pen);
    chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
  x->setRange(0, xMax > 0 ? xMax : 1);
  y->setRange(0, yMax > 0 ? yMax * 1.05 : 1);
  x->applyNiceNumbers();
  y->applyNiceNumbers();
}

void fillRemovalChart(QChart* chart, const std::vector<MetricsSession>& sessions) {
  reset(chart);
  chart->setTitle(QObject::tr("Removed per segment (mm³)"));
  QStringList categories;
  for (const auto& s : sessions)
    for (const auto& r : s.metrics.removed) {
      const QString name = QString::fromStdString(r.name);
      if (r.voxels != 0 && !categories.contains(name)) categories.append(name);
    }
  auto* series = new QHorizontalBarSeries;
  double maxValue = 0;
  for (const auto& s : sessions) {
    auto* set = new QBarSet(s.label);
    set->setColor(s.colour);
    set->setBorderColor(s.colour);
    for (const QString& name : categories) {
      double v = 0;
      for (const auto& r : s.metrics.removed)
        if (QString::fromStdString(r.name) == name) v = r.volumeMm3;
      set->append(v);
      maxValue = std::max(maxValue, v);
    }
    series->append(set);
  }
  chart->addSeries(series);
  auto* names = new QBarCategoryAxis;
  names->append(categories);
  auto* values = valueAxis(QObject::tr("volume (mm³)"));
  values->setRange(0, maxValue > 0 ? maxValue * 1.05 : 1);
  values->applyNiceNumbers();
  chart->addAxis(names, Qt::AlignLeft);
  chart->addAxis(values, Qt::AlignBottom);
  series->attachAxis(names);
  series->attachAxis(values);
}

}  // namespace fivrs::metrics_charts
