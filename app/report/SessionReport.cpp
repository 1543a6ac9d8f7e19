#include "SessionReport.h"

#include <QDirIterator>
#include <QFileInfo>
#include <QImage>

#include <exception>

#include "RemovedVolumePictures.h"
#include "ReportContent.h"
#include "ReportPdf.h"
#include "io/recording/SessionReader.h"
#include "io/replay/ExpertReference.h"
#include "io/replay/RecordingMetrics.h"

namespace fivrs::report {

namespace {

constexpr int kPictureSize = 640;

sim::SessionMetrics metricsOf(const recording::Recording& rec) {
  return sim::computeSessionMetrics(recording::metricsInput(rec));
}

std::vector<ReportPicture> pictures(const recording::Recording& rec, const std::string& anatomy,
                                    std::vector<std::string>& warnings) {
  std::vector<ReportPicture> out;
  try {
    const auto view = removedVolumeOf(rec, anatomy);
    std::vector<RgbImage> images;
    std::string why;
    const std::vector<View> views{{0, 0}, {90, 0}};
    if (!renderViews(view, kPictureSize, kPictureSize, views, &images, &why)) {
      warnings.push_back("no removed-volume pictures: " + why);
      return out;
    }
    out.push_back({toImage(images[0]), "Anterior view"});
    out.push_back({toImage(images[1]), "Lateral view (turned 90\u00b0)"});
  } catch (const std::exception& e) {
    warnings.push_back(std::string("no removed-volume pictures: ") + e.what());
  }
  return out;
}

}  // namespace

std::vector<std::string> findSessions(const std::string& folder) {
  std::vector<std::string> out;
  std::vector<QString> folders{QString::fromStdString(folder)};
  QDirIterator it(QString::fromStdString(folder), QDir::Dirs | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
  while (it.hasNext()) folders.push_back(it.next());
  std::sort(folders.begin(), folders.end());
  for (const QString& f : folders) {
    const std::vector<std::string> ids = recording::listSessions(f.toStdString());
    for (const std::string& id : ids) {
      // The session's first file names it (readRecording reads its siblings).
      const QStringList files = QDir(f).entryList({QString::fromStdString(id) + "_*.h5"}, QDir::Files, QDir::Name);
      if (!files.isEmpty()) out.push_back(QDir(f).filePath(files.front()).toStdString());
    }
  }
  return out;
}

ReportOutcome writeSessionReport(const ReportRequest& request) {
  ReportOutcome outcome;
  try {
    const recording::Recording rec = recording::readRecording(request.recording);
    for (const std::string& w : rec.warnings) outcome.warnings.push_back(w);
    ReportContent content = buildReportContent(rec, metricsOf(rec));
    if (!request.references.empty()) {
      if (!QFileInfo(QString::fromStdString(request.references)).isDir()) {
        outcome.error = "--reference " + request.references + " is not a folder of recordings";
        return outcome;
      }
      std::vector<sim::SessionMetrics> references;
      // The final product's expert cavity: only the references drilled on this session's anatomy.
      recording::ExpertReferenceBuilder experts;
      std::size_t otherAnatomy = 0;
      for (const std::string& path : findSessions(request.references)) {
        try {
          const recording::Recording r = recording::readRecording(path);
          if (r.meta.sessionId == rec.meta.sessionId && r.files == rec.files) continue;  // the session itself
          references.push_back(metricsOf(r));
          if (r.meta.anatomySha256 == rec.meta.anatomySha256 && r.meta.geometry.sameGrid(rec.meta.geometry))
            experts.add(r, path);
          else
            ++otherAnatomy;
        } catch (const std::exception& e) {
          outcome.warnings.push_back(std::string("reference skipped: ") + e.what());
        }
      }
      if (references.empty()) {
        outcome.error = "no reference session could be read under " + request.references;
        return outcome;
      }
      addReferences(content, references);
      if (experts.sessions() > 0) {
        content.finalProduct = recording::finalProductOf(rec, *experts.reference(), request.references);
        content.finalProductSessions = experts.sessions();
        for (const std::string& n : content.finalProduct->notes) content.notes.push_back("Final product: " + n + ".");
      }
      if (otherAnatomy > 0)
        content.notes.push_back(std::to_string(otherAnatomy) + " reference session(s) drilled another anatomy: in the "
                                "metrics' ranges, not in the final product's expert cavity.");
    }
    const std::vector<ReportPicture> pics = pictures(rec, request.anatomy, outcome.warnings);
    for (const std::string& w : outcome.warnings) content.notes.push_back(w);
    QString error;
    if (!writeReportPdf(content, pics, QString::fromStdString(request.out), &error)) {
      outcome.error = error.toStdString();
      return outcome;
    }
    outcome.ok = true;
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  return outcome;
}

}  // namespace fivrs::report
