#include "MetricsDock.h"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

#include "app/report/SessionReport.h"
#include "sim/metrics/ScalarMetrics.h"

namespace fivrs {

namespace {

QString fixed(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

QChartView* makeChartView(QWidget* parent) {
  auto* view = new QChartView(new QChart, parent);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(180);
  return view;
}

QTableWidget* makeTable(QWidget* parent) {
  auto* table = new QTableWidget(parent);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->verticalHeader()->setDefaultSectionSize(table->fontMetrics().height() + 6);
  table->horizontalHeader()->setStretchLastSection(true);
  return table;
}

bool writeFile(const QString& path, const std::string& text, QString* error) {
  QSaveFile file(path);  // all or nothing: a failed export never leaves half a file
  if (file.open(QIODevice::WriteOnly) &&
      file.write(text.data(), qint64(text.size())) == qint64(text.size()) && file.commit())
    return true;
  if (error) *error = QObject::tr("Cannot write %1: %2").arg(path, file.errorString());
  return false;
}

// One summary row: its title and how to read it off a session.
struct SummaryRow {
  QString title;
  std::function<QString(const sim::SessionMetrics&)> value;
};

std::vector<SummaryRow> summaryRows(const std::vector<MetricsSession>& sessions) {
  using M = sim::SessionMetrics;
  std::vector<SummaryRow> rows;
  // The scalar metrics (sim/metrics/ScalarMetrics.h), each read off a session by its position.
  const std::vector<sim::ScalarMetric> titles = sim::scalarMetrics(M{});
  for (std::size_t i = 0; i < titles.size(); ++i) {
    const sim::ScalarMetric& t = titles[i];
    const QString unit = QString::fromStdString(t.unit);
    rows.push_back({QString::fromStdString(t.title) + (unit.isEmpty() ? QString() : " (" + unit + ")"),
                    [i](const M& m) {
                      const sim::ScalarMetric x = sim::scalarMetrics(m)[i];
                      return fixed(x.value, x.decimals);
                    }});
  }
  // Segments and burrs: the union over the sessions, so every column lines up.
  QStringList segments, burrs;
  for (const auto& s : sessions) {
    for (const auto& r : s.metrics.removed)
      if (r.voxels != 0 && !segments.contains(QString::fromStdString(r.name)))
        segments.append(QString::fromStdString(r.name));
    for (const auto& b : s.metrics.burrTimeFractions)
      if (!burrs.contains(QString::fromStdString(b.first))) burrs.append(QString::fromStdString(b.first));
  }
  for (const QString& name : segments)
    rows.push_back({QObject::tr("Removed: %1 (mm³)").arg(name), [name](const M& m) {
                      for (const auto& r : m.removed)
                        if (QString::fromStdString(r.name) == name) return fixed(r.volumeMm3, 2);
                      return fixed(0, 2);
                    }});
  for (const QString& label : burrs)
    rows.push_back({QObject::tr("Burr %1 (%)").arg(label), [label](const M& m) {
                      for (const auto& b : m.burrTimeFractions)
                        if (QString::fromStdString(b.first) == label) return fixed(100 * b.second, 0);
                      return fixed(0, 0);
                    }});
  // Eye tracking, when a session has it ("–" for the sessions without).
  if (std::any_of(sessions.begin(), sessions.end(), [](const MetricsSession& s) { return bool(s.metrics.gaze); })) {
    const auto gaze = [](std::function<QString(const sim::GazeMetrics&)> f) {
      return [f](const M& m) { return m.gaze ? f(*m.gaze) : QStringLiteral("–"); };
    };
    rows.push_back({QObject::tr("Fixations"), gaze([](const sim::GazeMetrics& g) { return QString::number(g.fixations.size()); })});
    rows.push_back({QObject::tr("Mean fixation (s)"), gaze([](const sim::GazeMetrics& g) { return fixed(g.meanFixationS(), 2); })});
    rows.push_back({QObject::tr("Blinks"), gaze([](const sim::GazeMetrics& g) { return QString::number(g.blinks.size()); })});
    // Dwell per segment looked at (known when the segmentation camera was recorded).
    QStringList looked;
    for (const auto& s : sessions)
      if (s.metrics.gaze)
        for (const auto& d : s.metrics.gaze->dwellS)
          if (!looked.contains(QString::fromStdString(d.first))) looked.append(QString::fromStdString(d.first));
    for (const QString& name : looked)
      rows.push_back({QObject::tr("Dwell: %1 (s)").arg(name), gaze([name](const sim::GazeMetrics& g) {
                        for (const auto& d : g.dwellS)
                          if (QString::fromStdString(d.first) == name) return fixed(d.second, 2);
                        return fixed(0, 2);
                      })});
  }
  return rows;
}

}  // namespace

MetricsDock::MetricsDock(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  auto* top = new QHBoxLayout;
  list_ = new QListWidget(this);
  list_->setToolTip(tr("Sessions shown side by side; the selected one's strokes are listed"));
  list_->setMaximumHeight(list_->fontMetrics().height() * 5);
  top->addWidget(list_, 1);
  auto* buttons = new QVBoxLayout;
  exportCsv_ = new QPushButton(tr("Export CSV…"), this);
  exportCsv_->setToolTip(tr("Summary (one column per session) and every stroke, for a spreadsheet or R"));
  exportJson_ = new QPushButton(tr("Export JSON…"), this);
  exportJson_->setToolTip(tr("Every session's metrics as fivrs-cli metrics --json prints them"));
  clear_ = new QPushButton(tr("Clear"), this);
  report_ = new QPushButton(tr("Report…"), this);
  report_->setToolTip(tr("A PDF report of the selected session: metrics, plots, removed volume, critical events"));
  auto* reportMenu = new QMenu(report_);
  reportMenu->addAction(tr("Report…"), this, [this] { chooseAndReport(false); });
  reportMenu->addAction(tr("Report against reference sessions…"), this, [this] { chooseAndReport(true); });
  report_->setMenu(reportMenu);
  buttons->addWidget(report_);
  buttons->addWidget(exportCsv_);
  buttons->addWidget(exportJson_);
  buttons->addWidget(clear_);
  buttons->addStretch();
  top->addLayout(buttons);
  layout->addLayout(top);

  tabs_ = new QTabWidget(this);
  summary_ = makeTable(this);
  tabs_->addTab(summary_, tr("Summary"));
  auto* time = new QSplitter(Qt::Vertical, this);
  force_ = makeChartView(time);
  speed_ = makeChartView(time);
  time->addWidget(force_);
  time->addWidget(speed_);
  tabs_->addTab(time, tr("Force && speed"));
  removal_ = makeChartView(this);
  tabs_->addTab(removal_, tr("Removal"));
  strokes_ = makeTable(this);
  strokes_->setColumnCount(10);
  strokes_->setHorizontalHeaderLabels({tr("Start (s)"), tr("Duration (s)"), tr("Length (mm)"),
                                       tr("Velocity (mm/s)"), tr("Accel. (mm/s²)"), tr("Jerk (mm/s³)"),
                                       tr("Curvature (1/mm)"), tr("Force (N)"), tr("Force-axis (°)"),
                                       tr("Voxels")});
  tabs_->addTab(strokes_, tr("Strokes"));
  layout->addWidget(tabs_, 1);

  connect(list_, &QListWidget::currentRowChanged, this, &MetricsDock::showStrokes);
  connect(list_, &QListWidget::currentRowChanged, this, &MetricsDock::updateReportButton);
  connect(exportCsv_, &QPushButton::clicked, this, [this] { chooseAndExport(false); });
  connect(exportJson_, &QPushButton::clicked, this, [this] { chooseAndExport(true); });
  connect(clear_, &QPushButton::clicked, this, &MetricsDock::clear);
  applyThemes();
  rebuild();
}

QChart* MetricsDock::forceChart() const { return force_->chart(); }
QChart* MetricsDock::speedChart() const { return speed_->chart(); }
QChart* MetricsDock::removalChart() const { return removal_->chart(); }

void MetricsDock::addSession(const QString& label, const sim::SessionMetrics& metrics,
                             const sim::MetricsInput& input, const QString& recordingPath) {
  sessions_.push_back(metrics_charts::makeSession(label, metrics, input,
                                                  metrics_charts::sessionColour(sessionCount())));
  sessions_.back().recordingPath = recordingPath;
  auto* item = new QListWidgetItem(label, list_);
  QPixmap swatch(12, 12);
  swatch.fill(sessions_.back().colour);
  item->setIcon(QIcon(swatch));
  rebuild();
  list_->setCurrentRow(sessionCount() - 1);
}

void MetricsDock::clear() {
  sessions_.clear();
  list_->clear();
  rebuild();
  showStrokes(-1);
}

void MetricsDock::rebuild() {
  metrics_charts::fillTimeChart(forceChart(), sessions_, metrics_charts::TimeSeries::Force);
  metrics_charts::fillTimeChart(speedChart(), sessions_, metrics_charts::TimeSeries::Speed);
  metrics_charts::fillRemovalChart(removalChart(), sessions_);
  fillSummary();
  exportCsv_->setEnabled(!sessions_.empty());
  exportJson_->setEnabled(!sessions_.empty());
  clear_->setEnabled(!sessions_.empty());
  updateReportButton();
}

void MetricsDock::updateReportButton() {
  const int row = list_->currentRow();
  report_->setEnabled(row >= 0 && row < sessionCount() && !sessions_[std::size_t(row)].recordingPath.isEmpty());
}

bool MetricsDock::writeReport(const QString& path, const QString& referenceFolder, QString* error,
                              QStringList* notes) const {
  const int row = list_->currentRow();
  if (row < 0 || row >= sessionCount() || sessions_[std::size_t(row)].recordingPath.isEmpty()) {
    if (error) *error = tr("Select a session read from a recording first.");
    return false;
  }
  report::ReportRequest request;
  request.recording = sessions_[std::size_t(row)].recordingPath.toStdString();
  request.references = referenceFolder.toStdString();
  request.out = path.toStdString();
  // On this thread: the pictures render with VTK offscreen, which is not safe beside the views'
  // own rendering from a worker thread. A report takes a second or two.
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const report::ReportOutcome outcome = report::writeSessionReport(request);
  QApplication::restoreOverrideCursor();
  if (notes)
    for (const std::string& w : outcome.warnings) notes->append(QString::fromStdString(w));
  if (!outcome.ok && error) *error = QString::fromStdString(outcome.error);
  return outcome.ok;
}

void MetricsDock::chooseAndReport(bool withReferences) {
  QString references;
  if (withReferences) {
    references = QFileDialog::getExistingDirectory(this, tr("Folder of reference sessions (e.g. attendings')"));
    if (references.isEmpty()) return;
  }
  const QString path = QFileDialog::getSaveFileName(this, tr("Save the session report"), QStringLiteral("report.pdf"),
                                                    tr("PDF (*.pdf)"));
  if (path.isEmpty()) return;
  QString error;
  QStringList notes;
  if (!writeReport(path, references, &error, &notes)) QMessageBox::warning(this, tr("Session report"), error);
  else if (!notes.isEmpty()) QMessageBox::information(this, tr("Session report"), notes.join("\n"));
}

void MetricsDock::fillSummary() {
  const auto rows = summaryRows(sessions_);
  summary_->clear();
  summary_->setRowCount(int(rows.size()));
  summary_->setColumnCount(int(sessions_.size()));
  QStringList titles, labels;
  for (const auto& r : rows) titles.append(r.title);
  for (const auto& s : sessions_) labels.append(s.label);
  summary_->setVerticalHeaderLabels(titles);
  summary_->setHorizontalHeaderLabels(labels);
  for (int c = 0; c < int(sessions_.size()); ++c) {
    summary_->horizontalHeaderItem(c)->setForeground(sessions_[std::size_t(c)].colour);
    for (int r = 0; r < int(rows.size()); ++r) {
      auto* item = new QTableWidgetItem(rows[std::size_t(r)].value(sessions_[std::size_t(c)].metrics));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      summary_->setItem(r, c, item);
    }
  }
}

void MetricsDock::showStrokes(int row) {
  strokes_->setRowCount(0);
  if (row < 0 || row >= sessionCount()) return;
  const auto& strokes = sessions_[std::size_t(row)].metrics.strokes;
  strokes_->setRowCount(int(strokes.size()));
  for (int r = 0; r < int(strokes.size()); ++r) {
    const auto& s = strokes[std::size_t(r)];
    const QString cells[] = {fixed(s.startS, 2),          fixed(s.durationS(), 2),
                             fixed(s.pathLengthMm, 1),    fixed(s.meanVelocityMmS, 1),
                             fixed(s.meanAccelerationMmS2, 0), fixed(s.meanJerkMmS3, 0),
                             fixed(s.meanCurvaturePerMm, 3), fixed(s.meanForceN, 2),
                             fixed(s.meanForceAxisAngleDeg, 0), QString::number(s.voxelsRemoved)};
    for (int c = 0; c < 10; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      strokes_->setItem(r, c, item);
    }
  }
  strokes_->resizeColumnsToContents();
}

std::vector<sim::LabelledMetrics> MetricsDock::labelled() const {
  std::vector<sim::LabelledMetrics> out;
  for (const auto& s : sessions_) out.push_back({s.label.toStdString(), &s.metrics});
  return out;
}

bool MetricsDock::exportCsv(const QString& path, QString* error) const {
  return writeFile(path, sim::comparisonCsv(labelled()), error);
}

bool MetricsDock::exportJson(const QString& path, QString* error) const {
  return writeFile(path, sim::comparisonJson(labelled()) + "\n", error);
}

void MetricsDock::chooseAndExport(bool json) {
  const QString path = QFileDialog::getSaveFileName(
      this, json ? tr("Export metrics as JSON") : tr("Export metrics as CSV"),
      json ? QStringLiteral("metrics.json") : QStringLiteral("metrics.csv"),
      json ? tr("JSON (*.json)") : tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!(json ? exportJson(path, &error) : exportCsv(path, &error)))
    QMessageBox::warning(this, tr("Export metrics"), error);
}

void MetricsDock::applyThemes() {
  const bool dark = palette().color(QPalette::Window).lightness() < 128;
  for (QChart* chart : {forceChart(), speedChart(), removalChart()}) metrics_charts::applyTheme(chart, dark);
}

void MetricsDock::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::PaletteChange) {
    applyThemes();  // a theme resets the series' colours: draw them again
    rebuild();
  }
}

}  // namespace fivrs
