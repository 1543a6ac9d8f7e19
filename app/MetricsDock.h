#pragma once
// The Metrics dock: the skill metrics of one or more drilling sessions side by side. A summary
// table (one column per session), force and speed over time, removal per segment and the
// strokes of the session selected in the list; Export CSV... / Export JSON... write every
// session listed (sim::comparisonCsv / comparisonJson). The window computes the metrics
// (sim::computeSessionMetrics) and hands them in with addSession(). Report... writes the selected
// session's report (app/report/SessionReport.h), optionally against a folder of reference sessions.
#include <QWidget>
#include <vector>

#include "MetricsCharts.h"

class QChart;
class QChartView;
class QListWidget;
class QPushButton;
class QTabWidget;
class QTableWidget;

namespace fivrs {

class MetricsDock : public QWidget {
  Q_OBJECT
 public:
  explicit MetricsDock(QWidget* parent = nullptr);

  // Adds a session (the time series are taken from `input`) and selects it.
  void addSession(const QString& label, const sim::SessionMetrics& metrics,
                  const sim::MetricsInput& input, const QString& recordingPath = {});
  void clear();
  int sessionCount() const { return int(sessions_.size()); }

  // What the export buttons write, without the file dialog. false with a message on failure.
  bool exportCsv(const QString& path, QString* error = nullptr) const;
  bool exportJson(const QString& path, QString* error = nullptr) const;
  // What Report... writes for the selected session, without the dialogs: the PDF at `path`,
  // against the sessions under `referenceFolder` when given. Warnings (no pictures...) in *notes.
  bool writeReport(const QString& path, const QString& referenceFolder, QString* error = nullptr,
                   QStringList* notes = nullptr) const;

  QListWidget* sessionList() const { return list_; }
  QTableWidget* summaryTable() const { return summary_; }
  QTableWidget* strokeTable() const { return strokes_; }
  QTabWidget* tabs() const { return tabs_; }
  QChart* forceChart() const;
  QChart* speedChart() const;
  QChart* removalChart() const;
  QPushButton* exportCsvButton() const { return exportCsv_; }
  QPushButton* exportJsonButton() const { return exportJson_; }
  QPushButton* reportButton() const { return report_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuild();
  void fillSummary();
  void showStrokes(int row);
  void chooseAndExport(bool json);
  void chooseAndReport(bool withReferences);
  void updateReportButton();
  void applyThemes();
  std::vector<sim::LabelledMetrics> labelled() const;

  std::vector<MetricsSession> sessions_;
  QListWidget* list_;
  QPushButton* exportCsv_;
  QPushButton* exportJson_;
  QPushButton* clear_;
  QPushButton* report_;
  QTabWidget* tabs_;
  QTableWidget* summary_;
  QTableWidget* strokes_;
  QChartView* force_;
  QChartView* speed_;
  QChartView* removal_;
};

}  // namespace fivrs
