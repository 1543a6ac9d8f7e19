#pragma once
// A small plot of the recorded force magnitude over a session, with a vertical cursor at the
// replay time; clicking it asks to seek there. Qt Charts draws it.
#include <QChartView>
#include <QPointF>
#include <vector>

class QLineSeries;
class QValueAxis;

namespace fivrs {

class ForcePlot : public QChartView {
  Q_OBJECT
 public:
  explicit ForcePlot(QWidget* parent = nullptr);

  // Points (time s, |F| N) in time order over [0, duration]; empty clears the plot.
  void setSeries(const std::vector<QPointF>& points, double duration);
  void setCursorTime(double t);
  double cursorTime() const { return cursorTime_; }
  int pointCount() const;

 signals:
  void timeClicked(double t);

 protected:
  void mousePressEvent(QMouseEvent* event) override;

 private:
  QLineSeries* force_ = nullptr;
  QLineSeries* cursor_ = nullptr;
  QValueAxis* x_ = nullptr;
  QValueAxis* y_ = nullptr;
  double cursorTime_ = 0.0;
};

}  // namespace fivrs
