#include "ReportPdf.h"

#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>

#include <cmath>

#include "ReportPlot.h"

namespace fivrs::report {

namespace {

constexpr int kDpi = 150;
constexpr std::size_t kMaxEventRows = 40;

QString fixed(double v, int decimals) { return std::isfinite(v) ? QString::number(v, 'f', decimals) : "\u2013"; }
QString withUnit(double v, const std::string& unit) {
  const int decimals = std::abs(v) >= 100 ? 0 : std::abs(v) >= 10 ? 1 : 2;
  return fixed(v, unit.empty() ? 0 : decimals) + (unit.empty() ? "" : " " + QString::fromStdString(unit));
}
QString text(const std::string& s) { return QString::fromStdString(s); }

// Lays blocks out top to bottom, starting a new page when a block does not fit.
class PageFlow {
 public:
  PageFlow(QPdfWriter& writer, QPainter& painter) : writer_(writer), p_(painter) {
    page_ = QRectF(0, 0, writer.width(), writer.height());
    y_ = page_.top();
    line_ = QFontMetricsF(p_.font()).height();
  }
  QPainter& painter() { return p_; }
  double width() const { return page_.width(); }
  double line() const { return line_; }
  // The rectangle of a block `height` tall, on this page or the next.
  QRectF take(double height) {
    if (y_ + height > page_.bottom() && y_ > page_.top()) newPage();
    const QRectF r(page_.left(), y_, page_.width(), height);
    y_ += height;
    return r;
  }
  void newPage() {
    writer_.newPage();
    y_ = page_.top();
  }
  void space(double lines) { y_ += lines * line_; }

  void heading(const QString& title, double scale = 1.4) {
    p_.save();
    QFont f = p_.font();
    f.setBold(true);
    f.setPointSizeF(f.pointSizeF() * scale);
    p_.setFont(f);
    const double h = QFontMetricsF(f).height() * 1.3;
    p_.drawText(take(h), Qt::AlignLeft | Qt::AlignBottom, title);
    p_.restore();
    space(0.3);
  }
  void paragraph(const QString& s) {
    const QRectF bound = p_.boundingRect(QRectF(0, 0, width(), 1e6), Qt::TextWordWrap, s);
    p_.drawText(take(bound.height() + 0.3 * line_), Qt::TextWordWrap, s);
  }
  // Columns as fractions of the width; the first row is the header (bold).
  void table(const std::vector<double>& columns, const std::vector<QStringList>& rows) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const QRectF row = take(line_ * 1.25);
      p_.save();
      if (r == 0) {
        QFont f = p_.font();
        f.setBold(true);
        p_.setFont(f);
      } else if (r % 2 == 0) {
        p_.fillRect(row, QColor(242, 242, 242));
      }
      double x = row.left();
      for (int c = 0; c < rows[r].size() && std::size_t(c) < columns.size(); ++c) {
        const double w = columns[std::size_t(c)] * row.width();
        p_.drawText(QRectF(x + 4, row.top(), w - 8, row.height()), Qt::AlignLeft | Qt::AlignVCenter, rows[r][c]);
        x += w;
      }
      p_.restore();
    }
    space(0.6);
  }

 private:
  QPdfWriter& writer_;
  QPainter& p_;
  QRectF page_;
  double y_ = 0, line_ = 10;
};

// A bar for the reference range (min to max, median tick) with this session's value as a dot.
void drawRangeBar(QPainter& p, const QRectF& r, const ReferenceRange& ref, double value) {
  const double lo = std::min(ref.min, value), hi = std::max(ref.max, value);
  const double span = hi > lo ? hi - lo : 1.0;
  auto x = [&](double v) { return r.left() + (v - lo) / span * r.width(); };
  const double mid = r.center().y();
  p.save();
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(190, 210, 235));
  p.drawRect(QRectF(x(ref.min), mid - r.height() * 0.2, std::max(1.0, x(ref.max) - x(ref.min)), r.height() * 0.4));
  p.setPen(QPen(QColor(40, 70, 130), 0));
  p.drawLine(QPointF(x(ref.median), mid - r.height() * 0.3), QPointF(x(ref.median), mid + r.height() * 0.3));
  const bool inside = value >= ref.min && value <= ref.max;
  p.setPen(Qt::NoPen);
  p.setBrush(inside ? QColor(30, 140, 60) : QColor(210, 40, 30));
  const double d = r.height() * 0.45;
  p.drawEllipse(QPointF(x(value), mid), d / 2, d / 2);
  p.restore();
}

// The cavity against the reference sessions' (the tb_skills_analysis metrics' final-product companion).
void finalProduct(PageFlow& flow, const ReportContent& c) {
  if (!c.finalProduct) return;
  const sim::FinalProductScore& s = *c.finalProduct;
  flow.heading("Final product", 1.2);
  flow.paragraph(QString("The removed volume against the expert cavity: the voxels at least half of the %1 reference "
                         "session(s) on this anatomy removed.")
                     .arg(c.finalProductSessions));
  std::vector<QStringList> rows{{"Measure", "This session"},
                                {"Dice with the expert cavity", fixed(s.dice, 3)},
                                {"Removed outside it", withUnit(s.removedOutsideMm3, "mm\u00b3")},
                                {"Expert cavity", withUnit(s.expertVolumeMm3, "mm\u00b3")}};
  // Segment names can be long (Superior_Vestibular_Nerve): a wide first column.
  for (const auto& [name, mm] : s.closestCriticalMm) rows.push_back({"Closest approach: " + text(name), fixed(mm, 2) + " mm"});
  flow.table({0.6, 0.4}, rows);
}

void headerAndMetrics(PageFlow& flow, const ReportContent& c) {
  flow.heading("Drilling session report", 1.8);
  flow.table({0.25, 0.75}, {{"", ""},
                            {"Participant", text(c.participant)},
                            {"Anatomy", text(c.anatomy)},
                            {"Session", text(c.sessionId)},
                            {"Date (UTC)", text(c.dateUtc)},
                            {"Duration", fixed(c.durationS, 1) + " s"}});
  flow.heading("Metrics");
  if (c.referenceSessions > 0)
    flow.paragraph(QString("Reference: %1 session(s). The bar spans their range, the tick is their median; the dot "
                           "is this session (green inside the range, red outside).")
                       .arg(c.referenceSessions));
  std::vector<QStringList> rows{{"Metric", "This session", c.referenceSessions ? "Reference min \u2013 max (median)" : "", ""}};
  for (const MetricRow& m : c.metrics) {
    QString ref;
    if (m.reference)
      ref = withUnit(m.reference->min, m.unit) + " \u2013 " + withUnit(m.reference->max, m.unit) + " (" +
            withUnit(m.reference->median, m.unit) + ")";
    rows.push_back({text(m.name), withUnit(m.value, m.unit), ref, ""});
  }
  const std::vector<double> columns{0.28, 0.18, 0.34, 0.20};
  // The table first, then the bars drawn into its last column, row by row.
  const double top = flow.take(0).top();
  flow.table(columns, rows);
  QPainter& p = flow.painter();
  for (std::size_t i = 0; i < c.metrics.size(); ++i) {
    if (!c.metrics[i].reference) continue;
    const double rowTop = top + (double(i) + 1) * flow.line() * 1.25;
    drawRangeBar(p, QRectF(0.81 * flow.width(), rowTop, 0.18 * flow.width(), flow.line() * 1.25),
                 *c.metrics[i].reference, c.metrics[i].value);
  }
  if (!c.removedBySegment.empty()) {
    flow.heading("Removed by segment", 1.2);
    std::vector<QStringList> seg{{"Segment", "Voxels", "Volume", ""}};
    for (const sim::SegmentRemoval& r : c.removedBySegment)
      seg.push_back({text(r.name) + (r.critical ? "  (critical)" : ""), QString::number(r.voxels),
                     withUnit(r.volumeMm3, "mm\u00b3"), ""});
    flow.table({0.4, 0.2, 0.2, 0.2}, seg);
  }
  finalProduct(flow, c);
}

void plots(PageFlow& flow, const ReportContent& c) {
  flow.newPage();
  flow.heading("Over time");
  const double h = flow.line() * 14;
  for (const Series& s : c.series) {
    drawSeries(flow.painter(), flow.take(h), s);
    flow.space(1.0);
  }
}

void picturesAndEvents(PageFlow& flow, const ReportContent& c, const std::vector<ReportPicture>& pictures) {
  flow.newPage();
  flow.heading("Removed volume");
  if (pictures.empty()) {
    flow.paragraph("No picture: the removed volume could not be rendered here (it needs OpenGL on an X display).");
  } else {
    flow.paragraph("The voxels this session removed, in the colour of the segment they belonged to; removed voxels of "
                   "a critical structure in red; intact critical structures half transparent; the rest of the "
                   "anatomy faint grey.");
    const double gap = flow.line();
    const double w = (flow.width() - gap * double(pictures.size() - 1)) / double(pictures.size());
    double h = 0;
    for (const ReportPicture& pic : pictures)
      h = std::max(h, pic.image.isNull() ? 0.0 : w * pic.image.height() / std::max(1, pic.image.width()));
    const QRectF block = flow.take(h + flow.line() * 1.5);
    for (std::size_t i = 0; i < pictures.size(); ++i) {
      const QRectF r(block.left() + double(i) * (w + gap), block.top(), w, h);
      flow.painter().drawImage(r, pictures[i].image);
      flow.painter().drawText(QRectF(r.left(), r.bottom(), w, flow.line() * 1.4), Qt::AlignCenter, pictures[i].caption);
    }
    flow.space(0.5);
  }
  flow.heading("Critical structures");
  if (c.structures.empty()) {
    flow.paragraph("The anatomy has no critical structure.");
  } else {
    std::vector<QStringList> rows{{"Structure", "Closest approach", "At", "Warnings", "Voxels removed"}};
    for (const StructureSummary& s : c.structures)
      rows.push_back({text(s.name), fixed(s.closestMm, 2) + " mm", std::isfinite(s.closestMm) ? fixed(s.closestAtS, 1) + " s" : "",
                      QString::number(s.warnings), QString::number(s.voxelsRemoved)});
    flow.table({0.3, 0.2, 0.15, 0.15, 0.2}, rows);
  }
  flow.heading("Critical-structure events", 1.2);
  if (c.events.empty()) {
    flow.paragraph("None: the burr never came within the warning margin of a critical structure.");
  } else {
    std::vector<QStringList> rows{{"Time", "Structure", "Event", "Closest", "Lasted"}};
    for (std::size_t i = 0; i < c.events.size() && i < kMaxEventRows; ++i) {
      const CriticalEvent& e = c.events[i];
      rows.push_back({fixed(e.timeS, 2) + " s", text(e.structure), text(e.what), fixed(e.closestMm, 2) + " mm",
                      e.what == "warning" ? fixed(e.durationS, 2) + " s" : ""});
    }
    flow.table({0.15, 0.3, 0.15, 0.2, 0.2}, rows);
    if (c.events.size() > kMaxEventRows)
      flow.paragraph(QString("... and %1 more (fivrs-cli metrics REC --json lists them all).").arg(c.events.size() - kMaxEventRows));
  }
  for (const std::string& n : c.notes) flow.paragraph("Note: " + text(n));
}

}  // namespace

bool writeReportPdf(const ReportContent& content, const std::vector<ReportPicture>& pictures, const QString& path,
                    QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    if (error) *error = "cannot write " + path + ": " + file.errorString();
    return false;
  }
  {
    QPdfWriter writer(&file);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    writer.setResolution(kDpi);
    writer.setTitle("Drilling session report: " + QString::fromStdString(content.sessionId));
    writer.setCreator("FIVRS Workstation");
    QPainter painter;
    if (!painter.begin(&writer)) {
      if (error) *error = "cannot start a PDF in " + path;
      return false;
    }
    QFont font = painter.font();
    font.setPointSizeF(9.5);
    painter.setFont(font);
    PageFlow flow(writer, painter);
    headerAndMetrics(flow, content);
    plots(flow, content);
    picturesAndEvents(flow, content, pictures);
    painter.end();
  }
  if (!file.commit()) {
    if (error) *error = "cannot write " + path + ": " + file.errorString();
    return false;
  }
  return true;
}

}  // namespace fivrs::report
