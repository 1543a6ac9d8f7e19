#pragma once
// A time series drawn with QPainter into a rectangle: frame, axes with round tick values, the
// curve, an optional horizontal line (the warning margin). Used by the session report's pages.
#include <QPainter>
#include <QRectF>

#include <optional>

#include "ReportContent.h"

namespace fivrs::report {

struct PlotStyle {
  QColor curve{30, 90, 170};
  std::optional<double> markLine;  // a value drawn as a dashed red line (e.g. the margin)
};

void drawSeries(QPainter& p, const QRectF& area, const Series& s, const PlotStyle& style = {});

// Round steps for an axis from lo to hi with about `ticks` divisions (1, 2, 5 x 10^n).
double niceStep(double lo, double hi, int ticks);

}  // namespace fivrs::report
