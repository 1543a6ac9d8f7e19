#pragma once
// The session report as a PDF (Qt's QPdfWriter, A4): header, metrics with the reference
// sessions' ranges, plots over time, the removed-volume pictures and the critical-structure
// events. Needs a QGuiApplication (fonts); no widgets, no VTK: the pictures come rendered.
#include <QImage>
#include <QString>

#include <vector>

#include "ReportContent.h"

namespace fivrs::report {

struct ReportPicture {
  QImage image;
  QString caption;
};

// Writes `path` (replacing it only once the new file is complete). False with *error saying why.
bool writeReportPdf(const ReportContent& content, const std::vector<ReportPicture>& pictures, const QString& path,
                    QString* error);

}  // namespace fivrs::report
