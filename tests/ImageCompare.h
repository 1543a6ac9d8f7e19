#pragma once
// Render-baseline helpers for GUI tests: compare a rendered QImage with a PNG kept in
// tests/baselines/ (FIVRS_BASELINE_DIR), with tolerances loose enough for llvmpipe's rounding.
//
//   FIVRS_COMPARE_BASELINE(view.grabRendered(), "view3d_labels");
//   FIVRS_COMPARE_BASELINE_TOL(image, "slice_axial", (fivrs::test::BaselineTolerance{2.0, 0.01, 40}));
//
// FIVRS_UPDATE_BASELINES=1 in the environment writes the baseline and passes. A missing baseline
// fails (a test that compares with nothing checks nothing), and so does a mismatch: the actual
// image (and on a mismatch a difference image) is saved under the temp folder and named in the
// failure message.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QString>
#include <QTest>
#include <QtGlobal>

#include <algorithm>
#include <cstdlib>

#ifndef FIVRS_BASELINE_DIR
#define FIVRS_BASELINE_DIR "tests/baselines"
#endif

namespace fivrs::test {

struct ImageDiff {
  bool sameSize = false;
  double meanAbsDiff = 0.0;      // mean over all pixels and R, G, B channels, 0..255
  double fractionDiffering = 0;  // pixels whose largest channel difference exceeds the threshold
  int maxChannelDiff = 0;
};

// Alpha is ignored: renders are opaque, and PNG round trips may change it.
inline ImageDiff compareImages(const QImage& a, const QImage& b, int pixelThreshold = 40,
                               QImage* diffImage = nullptr) {
  ImageDiff d;
  if (a.isNull() || b.isNull() || a.size() != b.size()) return d;
  d.sameSize = true;
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  if (diffImage) *diffImage = QImage(x.size(), QImage::Format_RGB32);
  double sum = 0.0;
  long long over = 0;
  for (int r = 0; r < x.height(); ++r) {
    const QRgb* px = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const QRgb* py = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    QRgb* pd = diffImage ? reinterpret_cast<QRgb*>(diffImage->scanLine(r)) : nullptr;
    for (int c = 0; c < x.width(); ++c) {
      const int dr = std::abs(qRed(px[c]) - qRed(py[c]));
      const int dg = std::abs(qGreen(px[c]) - qGreen(py[c]));
      const int db = std::abs(qBlue(px[c]) - qBlue(py[c]));
      const int m = std::max({dr, dg, db});
      sum += dr + dg + db;
      d.maxChannelDiff = std::max(d.maxChannelDiff, m);
      if (m > pixelThreshold) ++over;
      if (pd) pd[c] = qRgb(std::min(255, dr * 4), std::min(255, dg * 4), std::min(255, db * 4));
    }
  }
  const double n = static_cast<double>(x.width()) * x.height();
  d.meanAbsDiff = sum / (3.0 * n);
  d.fractionDiffering = static_cast<double>(over) / n;
  return d;
}

struct BaselineTolerance {
  double maxMeanAbsDiff = 3.0;
  double maxFractionDiffering = 0.02;
  int pixelThreshold = 40;
};

struct BaselineResult {
  enum Status { Match, Mismatch, Missing, Updated, Error };
  Status status = Error;
  ImageDiff diff;
  QString baselinePath;
  QString message;
};

inline QString baselinePath(const QString& name) {
  return QDir(QStringLiteral(FIVRS_BASELINE_DIR)).filePath(name + QStringLiteral(".png"));
}

inline BaselineResult compareWithBaseline(const QImage& image, const QString& name,
                                          const BaselineTolerance& tol = {}) {
  BaselineResult res;
  res.baselinePath = baselinePath(name);
  if (image.isNull()) {
    res.message = QStringLiteral("rendered image is null");
    return res;
  }
  const bool update = qEnvironmentVariable("FIVRS_UPDATE_BASELINES") == QLatin1String("1");
  if (update) {
    QDir().mkpath(QFileInfo(res.baselinePath).absolutePath());
    if (!image.convertToFormat(QImage::Format_RGB32).save(res.baselinePath, "PNG")) {
      res.message = QStringLiteral("cannot write baseline %1").arg(res.baselinePath);
      return res;
    }
    res.status = BaselineResult::Updated;
    res.message = QStringLiteral("baseline %1 updated; look at it before committing").arg(res.baselinePath);
    return res;
  }
  const bool missing = !QFile::exists(res.baselinePath);
  const QImage baseline = missing ? QImage() : QImage(res.baselinePath);
  QImage diffImage;
  res.diff = compareImages(image, baseline, tol.pixelThreshold, &diffImage);
  const bool ok = !missing && res.diff.sameSize && res.diff.meanAbsDiff < tol.maxMeanAbsDiff &&
                  res.diff.fractionDiffering < tol.maxFractionDiffering;
  res.status = ok ? BaselineResult::Match : missing ? BaselineResult::Missing : BaselineResult::Mismatch;
  if (missing)
    res.message = QStringLiteral("%1: no baseline %2 (FIVRS_UPDATE_BASELINES=1 writes it; look at it "
                                 "before committing)").arg(name, res.baselinePath);
  else if (!res.diff.sameSize)
    res.message = QStringLiteral("%1: rendered %2x%3 but the baseline is %4x%5")
                      .arg(name).arg(image.width()).arg(image.height())
                      .arg(baseline.width()).arg(baseline.height());
  else
    res.message = QStringLiteral("%1: mean abs diff %2 (limit %3), %4 % of pixels differ by more "
                                 "than %5 (limit %6 %)")
                      .arg(name)
                      .arg(res.diff.meanAbsDiff, 0, 'f', 2).arg(tol.maxMeanAbsDiff)
                      .arg(100.0 * res.diff.fractionDiffering, 0, 'f', 2)
                      .arg(tol.pixelThreshold).arg(100.0 * tol.maxFractionDiffering);
  if (!ok) {
    const QString dir = QDir::temp().filePath(QStringLiteral("fivrs-baselines"));
    QDir().mkpath(dir);
    const QString actual = QDir(dir).filePath(name + QStringLiteral(".actual.png"));
    image.save(actual, "PNG");
    if (res.diff.sameSize) diffImage.save(QDir(dir).filePath(name + QStringLiteral(".diff.png")));
    res.message += QStringLiteral("; actual image saved as %1%2").arg(actual,
        missing ? QString() : QStringLiteral(" (FIVRS_UPDATE_BASELINES=1 rewrites the baseline)"));
  }
  return res;
}

}  // namespace fivrs::test

// For use inside a Qt Test function: passes, or fails with details (a missing baseline fails).
#define FIVRS_COMPARE_BASELINE_TOL(image, name, tolerance)                                     \
  do {                                                                                         \
    const ::fivrs::test::BaselineResult fivrsBaselineResult_ =                                 \
        ::fivrs::test::compareWithBaseline((image), QString(name), (tolerance));               \
    if (fivrsBaselineResult_.status == ::fivrs::test::BaselineResult::Updated)                 \
      qInfo("%s", qPrintable(fivrsBaselineResult_.message));                                   \
    QVERIFY2(fivrsBaselineResult_.status == ::fivrs::test::BaselineResult::Match ||            \
                 fivrsBaselineResult_.status == ::fivrs::test::BaselineResult::Updated,        \
             qPrintable(fivrsBaselineResult_.message));                                        \
  } while (false)
#define FIVRS_COMPARE_BASELINE(image, name) \
  FIVRS_COMPARE_BASELINE_TOL(image, name, ::fivrs::test::BaselineTolerance{})
