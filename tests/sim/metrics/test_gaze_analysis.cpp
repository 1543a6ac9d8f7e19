// Gaze analysis on synthetic gaze whose fixations, blinks and segments are known by construction:
// I-DT fixations (times, positions), blinks from confidence drops (and what is not a blink),
// pupil series per eye and unit, gaze -> segment through a synthetic label image (norm_pos's
// origin is bottom-left, images are stored top row first), dwell per segment, and the `gaze`
// object of the metrics JSON/CSV.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>
#include <cmath>

#include "sim/metrics/GazeAnalysis.h"
#include "sim/metrics/SessionMetrics.h"

using namespace fivrs::sim;

namespace {

constexpr double kRate = 120.0;
constexpr double kDt = 1.0 / kRate;

struct Span {
  double from, to;
  double x0, y0, x1, y1;     // position at `from` and at `to` (equal for a fixation)
  double confidence = 0.95;
};

// Samples at 120 Hz over the spans; +-0.004 deterministic jitter around the path.
std::vector<GazeSample> script(const std::vector<Span>& spans) {
  std::vector<GazeSample> out;
  int n = 0;
  for (const Span& s : spans) {
    for (double t = s.from; t < s.to - 1e-9; t += kDt, ++n) {
      const double f = (t - s.from) / (s.to - s.from);
      GazeSample g;
      g.time = t;
      const double jx = 0.004 * ((n * 7) % 5 - 2) / 2.0, jy = 0.004 * ((n * 3) % 5 - 2) / 2.0;
      g.normX = s.x0 + f * (s.x1 - s.x0) + jx;
      g.normY = s.y0 + f * (s.y1 - s.y0) + jy;
      g.confidence = s.confidence;
      out.push_back(g);
    }
  }
  return out;
}

Span still(double from, double to, double x, double y, double confidence = 0.95) {
  return {from, to, x, y, x, y, confidence};
}

// Four fixations, a saccade, a blink, a smooth pursuit (never a fixation) and a glance too short.
std::vector<GazeSample> scene() {
  return script({still(0.0, 0.6, 0.2, 0.3),
                 {0.6, 0.63, 0.2, 0.3, 0.8, 0.7},  // saccade
                 still(0.63, 1.5, 0.8, 0.7),
                 still(1.5, 1.7, 0.5, 0.1, 0.05),  // blink: 200 ms of low confidence
                 still(1.7, 2.5, 0.5, 0.5),
                 {2.5, 3.0, 0.55, 0.45, 0.95, 0.05},  // pursuit: 0.8 per second along x and y
                 still(3.0, 3.05, 0.1, 0.1),          // 50 ms: shorter than a fixation
                 {3.05, 3.1, 0.1, 0.1, 0.3, 0.8},
                 still(3.1, 4.0, 0.3, 0.8)});
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

#define VERIFY_NEAR(a, b, tol)                                                                   \
  QVERIFY2(near((a), (b), (tol)), qPrintable(QString("%1 = %2, expected %3 +- %4")               \
                                                 .arg(#a).arg((a), 0, 'g', 10).arg(b).arg(tol)))

// 100 x 50: left half label 10, top-right quarter 20, bottom-right 0 (background).
LabelImage quarters(uint32_t left = 10, uint32_t topRight = 20) {
  LabelImage image;
  image.width = 100;
  image.height = 50;
  image.labels.resize(100 * 50);
  for (int row = 0; row < 50; ++row)
    for (int col = 0; col < 100; ++col)
      image.labels[std::size_t(row * 100 + col)] = col < 50 ? left : (row < 25 ? topRight : 0);
  return image;
}

}  // namespace

class TestGazeAnalysis : public QObject {
  Q_OBJECT
 private slots:
  void fixationsOfAKnownScene() {
    const std::vector<Fixation> f = detectFixations(scene());
    struct Expected {
      double start, end, x, y;
    } expected[] = {{0.0, 0.6, 0.2, 0.3}, {0.63, 1.5, 0.8, 0.7}, {1.7, 2.5, 0.5, 0.5}, {3.1, 4.0, 0.3, 0.8}};
    QCOMPARE(f.size(), std::size_t(4));
    for (std::size_t k = 0; k < 4; ++k) {
      // Start within a sample (the saccade's last sample can join), end at the last sample.
      VERIFY_NEAR(f[k].start, expected[k].start, 1.01 * kDt);
      VERIFY_NEAR(f[k].start + f[k].duration, expected[k].end - kDt, 1.01 * kDt);
      VERIFY_NEAR(f[k].x, expected[k].x, 0.003);
      VERIFY_NEAR(f[k].y, expected[k].y, 0.003);
      QVERIFY(f[k].dispersion <= 0.03);
    }
  }

  void fixationThresholdsAreConfigurable() {
    GazeAnalysisOptions o;
    o.minFixationS = 0.04;  // now the 50 ms glance counts
    QCOMPARE(detectFixations(scene(), o).size(), std::size_t(5));
    o = {};
    o.maxDispersion = 0.002;  // below the jitter: nothing holds still enough
    QCOMPARE(detectFixations(scene(), o).size(), std::size_t(0));
    // In degrees (90 degree view): the jitter spans up to ~0.9 degrees per axis, the pursuit
    // moves ~9 degrees per axis in 0.1 s.
    o = {};
    o.dispersionUnit = GazeAnalysisOptions::DispersionUnit::Degrees;
    o.maxDispersion = 2.5;
    QCOMPARE(detectFixations(scene(), o).size(), std::size_t(4));
    // Low-confidence samples are ignored: with the threshold above 0.95 there is no data at all.
    o = {};
    o.minConfidence = 0.96;
    QCOMPARE(detectFixations(scene(), o).size(), std::size_t(0));
  }

  void blinksAreConfidenceDrops() {
    const std::vector<Blink> b = detectBlinks(scene());
    QCOMPARE(b.size(), std::size_t(1));
    VERIFY_NEAR(b[0].start, 1.5, 1.01 * kDt);
    VERIFY_NEAR(b[0].duration, 0.2, 1.01 * kDt);

    // Not blinks: 25 ms (too short), 800 ms (too long: eyes closed, or tracking lost), a drop at
    // the very start, a drop with a hole in the data (a silent tracker), one never recovered.
    std::vector<GazeSample> g = script({still(0.0, 0.1, 0.5, 0.5, 0.1), still(0.1, 1.0, 0.5, 0.5),
                                        still(1.0, 1.025, 0.5, 0.5, 0.1), still(1.025, 2.0, 0.5, 0.5),
                                        still(2.0, 2.8, 0.5, 0.5, 0.1), still(2.8, 3.5, 0.5, 0.5),
                                        still(3.5, 3.55, 0.5, 0.5, 0.1), still(3.8, 3.9, 0.5, 0.5, 0.1),
                                        still(3.9, 4.5, 0.5, 0.5), still(4.5, 4.7, 0.5, 0.5, 0.1)});
    QCOMPARE(detectBlinks(g).size(), std::size_t(0));
    GazeAnalysisOptions o;
    o.maxBlinkS = 1.0;
    QCOMPARE(detectBlinks(g, o).size(), std::size_t(1));  // the 800 ms one
  }

  void pupilSeriesPerEyeAndUnit() {
    std::vector<PupilSample> p;
    for (int n = 0; n < 100; ++n) {
      p.push_back({n * kDt, 0, 3.0 + 0.01 * (n % 2), true, 0.9});
      p.push_back({n * kDt, 1, 40.0, false, 0.9});
      p.push_back({n * kDt, 1, 99.0, false, 0.1});  // low confidence: left out
    }
    p.push_back({0.0, 0, 55.0, false, 0.9});  // a pixel value on a millimetre eye: left out
    const std::vector<PupilSeries> s = pupilSeries(p);
    QCOMPARE(s.size(), std::size_t(2));
    QCOMPARE(s[0].eye, 0);
    QVERIFY(s[0].millimetres);
    QCOMPARE(s[0].diameter.size(), std::size_t(100));
    VERIFY_NEAR(s[0].mean, 3.005, 1e-9);
    QCOMPARE(s[1].eye, 1);
    QVERIFY(!s[1].millimetres);
    VERIFY_NEAR(s[1].mean, 40.0, 1e-12);
  }

  void labelImageLookupIsBottomUp() {
    LabelImageSegmentMap map({{10, 0}, {20, 1}});
    QCOMPARE(map.segmentAt(0.0, 0.5, 0.5), -1);  // no frame yet
    map.addFrame(0.0, quarters());
    QCOMPARE(map.segmentAt(0.0, 0.25, 0.5), 0);   // left half
    QCOMPARE(map.segmentAt(0.0, 0.9, 0.9), 1);    // top right: y up
    QCOMPARE(map.segmentAt(0.0, 0.9, 0.1), -1);   // bottom right: background (label 0, not looked up)
    QCOMPARE(map.segmentAt(0.0, 0.9, 0.51), 1);   // row 24: the last row of the top quarter
    QCOMPARE(map.segmentAt(0.0, 0.9, 0.49), -1);  // row 25
    QCOMPARE(map.segmentAt(0.0, 1.0, 1.0), 1);    // the corner is in the image
    QCOMPARE(map.segmentAt(0.0, 1.2, 0.5), -1);   // beyond the image
    QCOMPARE(map.segmentAt(0.0, -0.1, 0.5), -1);
    QCOMPARE(map.segmentAt(0.0, NAN, 0.5), -1);
    // The camera moved at t = 1: the quarters swapped. Each time uses the frame it falls in.
    map.addFrame(1.0, quarters(20, 10));
    QCOMPARE(map.segmentAt(0.5, 0.25, 0.5), 0);
    QCOMPARE(map.segmentAt(1.0, 0.25, 0.5), 1);
    QCOMPARE(map.segmentAt(-5.0, 0.25, 0.5), 0);  // before the first frame: the first
    map.dropBefore(1.5);
    QCOMPARE(map.frameCount(), std::size_t(1));
    QCOMPARE(map.segmentAt(1.5, 0.25, 0.5), 1);
    // A frame that is not an image is not kept.
    map.addFrame(2.0, LabelImage{10, 10, {}});
    QCOMPARE(map.frameCount(), std::size_t(1));
  }

  void dwellPerSegmentOnALabelImage() {
    LabelImageSegmentMap map({{10, 0}, {20, 1}});
    map.addFrame(0.0, quarters());
    // 1 s on the left half (Bone), 0.5 s top right (nerve), 0.25 s bottom right (nothing),
    // 0.25 s of low confidence on the nerve (not counted), 0.5 s on Bone again.
    const std::vector<GazeSample> g = script({still(0.0, 1.0, 0.25, 0.5), still(1.0, 1.5, 0.75, 0.75),
                                              still(1.5, 1.75, 0.75, 0.25), still(1.75, 2.0, 0.75, 0.75, 0.2),
                                              still(2.0, 2.5, 0.25, 0.5)});
    const std::vector<double> dwell = dwellPerSegment(g, map.function(), 2);
    QCOMPARE(dwell.size(), std::size_t(2));
    VERIFY_NEAR(dwell[0], 1.5, 1.5 * kDt);  // the last sample counts no time
    VERIFY_NEAR(dwell[1], 0.5, 1.01 * kDt);

    const GazeMetrics m = analyseGaze(g, {}, map.function(), {"Bone", "Facial nerve"});
    QCOMPARE(m.samples, g.size());
    QCOMPARE(m.dwellS.size(), std::size_t(2));
    QCOMPARE(m.dwellS[0].first, std::string("Bone"));
    QCOMPARE(m.dwellS[1].first, std::string("Facial nerve"));
    QCOMPARE(m.fixations.size(), std::size_t(4));  // Bone, nerve, background, Bone
    QCOMPARE(m.fixations[0].segmentName, std::string("Bone"));
    QCOMPARE(m.fixations[1].segmentName, std::string("Facial nerve"));
    QCOMPARE(m.fixations[2].segment, -1);
    QCOMPARE(m.fixations[2].segmentName, std::string());
    QCOMPARE(m.fixations[3].segment, 0);
    // Without a segment map: no segments, no dwell.
    const GazeMetrics plain = analyseGaze(g, {}, {}, {"Bone", "Facial nerve"});
    QVERIFY(plain.dwellS.empty());
    QCOMPARE(plain.fixations[0].segment, -1);
  }

  void fixationSegmentIsTheMajorityOfItsSamples() {
    // One 1-s fixation whose first 40 % of samples are said to look at segment 0, the rest at
    // segment 1 (a table, as a recording's segmentation frames give it).
    const std::vector<GazeSample> g = script({still(0.0, 1.0, 0.5, 0.5)});
    std::vector<int> segment(g.size());
    for (std::size_t k = 0; k < g.size(); ++k) segment[k] = k < g.size() * 4 / 10 ? 0 : 1;
    const GazeSegmentFunction table = sampleSegmentFunction(g, segment);
    QCOMPARE(table(g[0].time, g[0].normX, g[0].normY), 0);
    QCOMPARE(table(g.back().time, g.back().normX, g.back().normY), 1);
    QCOMPARE(table(g[0].time, g[0].normX + 0.01, g[0].normY), -1);  // not a sample: none
    QCOMPARE(table(0.5 * (g[0].time + g[1].time), g[0].normX, g[0].normY), -1);
    // Two segments of one name: one dwell entry, summed.
    const GazeMetrics m = analyseGaze(g, {}, table, {"Bone", "Bone"});
    QCOMPARE(m.fixations.size(), std::size_t(1));
    QCOMPARE(m.fixations[0].segment, 1);
    QCOMPARE(m.dwellS.size(), std::size_t(1));
    QCOMPARE(m.dwellS[0].first, std::string("Bone"));
    VERIFY_NEAR(m.dwellS[0].second, 1.0, 1.5 * kDt);
    // Mostly on nothing: the fixation has no segment although some samples had one.
    for (std::size_t k = 0; k < g.size(); ++k) segment[k] = k < g.size() / 3 ? 0 : -1;
    const GazeMetrics none = analyseGaze(g, {}, sampleSegmentFunction(g, segment), {"Bone", "Nerve"});
    QCOMPARE(none.fixations[0].segment, -1);
    QCOMPARE(none.fixations[0].segmentName, std::string());
    // A tie goes to the segment the fixation reached first.
    std::vector<GazeSample> even(g.begin(), g.begin() + std::ptrdiff_t(g.size() / 2 * 2));
    for (std::size_t k = 0; k < even.size(); ++k) segment[k] = k % 2 ? 0 : 1;
    segment.resize(even.size());
    QCOMPARE(analyseGaze(even, {}, sampleSegmentFunction(even, segment), {"Bone", "Nerve"}).fixations[0].segment, 1);
  }

  void gazePixelIsBottomUp() {
    int col = -1, row = -1;
    QVERIFY(gazePixel(0.0, 1.0, 640, 480, &col, &row));
    QCOMPARE(col, 0);
    QCOMPARE(row, 0);  // y = 1 is the top row
    QVERIFY(gazePixel(1.0, 0.0, 640, 480, &col, &row));
    QCOMPARE(col, 639);
    QCOMPARE(row, 479);
    QVERIFY(gazePixel(0.25, 0.75, 640, 480, &col, &row));
    QCOMPARE(col, 160);
    QCOMPARE(row, 120);
    QVERIFY(!gazePixel(1.01, 0.5, 640, 480, &col, &row));
    QVERIFY(!gazePixel(0.5, NAN, 640, 480, &col, &row));
    QVERIFY(!gazePixel(0.5, 0.5, 0, 480, &col, &row));
  }

  void metricsJsonHasTheGazeObject() {
    MetricsInput in;
    in.segmentNames = {"Bone", "Facial nerve"};
    in.segmentCritical = {false, true};
    QVERIFY(!computeSessionMetrics(in).gaze);
    QVERIFY(!QJsonDocument::fromJson(QByteArray::fromStdString(computeSessionMetrics(in).toJson())).object().contains("gaze"));

    in.gaze = scene();
    for (int n = 0; n < 50; ++n) in.pupil.push_back({n * 0.01, 0, 3.5, true, 0.9});
    for (int n = 0; n < 50; ++n) in.pupil.push_back({n * 0.01, 1, 45.0, false, 0.9});
    const SessionMetrics m = computeSessionMetrics(in);
    QVERIFY(m.gaze);
    const QJsonObject g = QJsonDocument::fromJson(QByteArray::fromStdString(m.toJson())).object()["gaze"].toObject();
    QCOMPARE(g["samples"].toInt(), int(in.gaze.size()));
    const QJsonArray fixations = g["fixations"].toArray();
    QCOMPARE(fixations.size(), 4);
    const QJsonObject f = fixations[1].toObject();
    VERIFY_NEAR(f["start"].toDouble(), 0.63, 1.01 * kDt);
    VERIFY_NEAR(f["duration"].toDouble(), 1.5 - kDt - 0.63, 2.01 * kDt);
    QCOMPARE(f["position"].toArray().size(), 2);
    VERIFY_NEAR(f["position"].toArray()[0].toDouble(), 0.8, 0.003);
    QVERIFY(f["segment"].isNull());  // no segmentation camera
    QCOMPARE(g["fixation_count"].toInt(), 4);
    QCOMPARE(g["blinks"].toArray().size(), 1);
    VERIFY_NEAR(g["blinks"].toArray()[0].toObject()["duration"].toDouble(), 0.2, 1.01 * kDt);
    QVERIFY(g["dwell_s"].isObject() && g["dwell_s"].toObject().isEmpty());
    VERIFY_NEAR(g["pupil_diameter_mean"].toObject()["0"].toDouble(), 3.5, 1e-12);
    VERIFY_NEAR(g["pupil_diameter_mean"].toObject()["1"].toDouble(), 45.0, 1e-12);
    QCOMPARE(g["pupil_diameter_unit"].toObject()["0"].toString(), QString("mm"));
    QCOMPARE(g["pupil_diameter_unit"].toObject()["1"].toString(), QString("px"));

    // With a segment map the fixations are named and dwell is counted.
    LabelImageSegmentMap map({{10, 0}, {20, 1}});
    map.addFrame(0.0, quarters());
    in.gazeSegment = map.function();
    const QJsonObject named = QJsonDocument::fromJson(QByteArray::fromStdString(computeSessionMetrics(in).toJson()))
                                  .object()["gaze"].toObject();
    QCOMPARE(named["fixations"].toArray()[0].toObject()["segment"].toString(), QString("Bone"));
    QCOMPARE(named["fixations"].toArray()[1].toObject()["segment"].toString(), QString("Facial nerve"));
    QVERIFY(named["dwell_s"].toObject()["Bone"].toDouble() > 0.5);

    // CSV summary rows.
    const QString csv = QString::fromStdString(m.summaryCsv());
    QVERIFY2(csv.contains("\ngaze_fixations,4\n"), qPrintable(csv));
    QVERIFY(csv.contains("\ngaze_blinks,1\n"));
    QVERIFY(csv.contains("\npupil_diameter_mean_mm:0,3.5\n"));
  }
};

QTEST_GUILESS_MAIN(TestGazeAnalysis)
#include "test_gaze_analysis.moc"
