#pragma once
// The Metrics dock's charts (Qt Charts), filled from the sessions the dock holds. Kept apart
// from the dock so each stays small: the dock owns the widgets, this draws into them.
#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>
#include <functional>
#include <vector>

#include "sim/metrics/SessionMetrics.h"

class QChart;

namespace fivrs {

// One session as the dock shows it: the metrics and the two time series, already thinned out
// for plotting (the recording has them at 1 kHz; a chart does not need 600 000 points).
struct MetricsSession {
  QString label;
  sim::SessionMetrics metrics;
  QList<QPointF> force;  // |F| (N) over time (s)
  QList<QPointF> speed;  // mm/s over time (s), box-filtered as the metrics are
  QColor colour;
  QString recordingPath;  // where the session was read from (empty: not from a recording)
};

namespace metrics_charts {

// Min/max decimation: the samples are split into `buckets` equal runs and each run gives its
// minimum and maximum (in time order), so spikes survive thinning while the line stays
// at most 2 * buckets points.
QList<QPointF> envelope(const std::vector<double>& t, std::size_t n,
                        const std::function<double(std::size_t)>& value, int buckets = 1000);

// Builds a session's plot series from the input the metrics came from.
MetricsSession makeSession(const QString& label, const sim::SessionMetrics& metrics,
                           const sim::MetricsInput& input, const QColor& colour);

// A distinct colour for the n-th session, the same in every chart.
QColor sessionColour(int n);

// Light or dark chart theme to match the widget palette.
void applyTheme(QChart* chart, bool dark);

// One line per session: `force` or `speed` over time.
enum class TimeSeries { Force, Speed };
void fillTimeChart(QChart* chart, const std::vector<MetricsSession>& sessions, TimeSeries which);

// Horizontal bars, one set per session, one category per segment anything was removed from.
void fillRemovalChart(QChart* chart, const std::vector<MetricsSession>& sessions);

}  // namespace metrics_charts
}  // namespace fivrs
