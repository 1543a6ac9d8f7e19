// Skill metrics against values computed by hand on synthetic 1 kHz trajectories: a straight
// line, a circle of known curvature, constant acceleration, a back-and-forth path; drilling
// periods, removal per segment, critical violations, burr time and force-to-axis angle.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>
#include <cmath>
#include <functional>

#include "sim/metrics/SessionMetrics.h"

using namespace fivrs::sim;
using fivrs::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Poses at 1 kHz on [0, duration] along `path`, the drill axis +z, and one removal (segment 0)
// every 5 ms over the whole time, so the session is one drilling period.
MetricsInput sampled(double duration, const std::function<Vec3(double)>& path) {
  MetricsInput in;
  const int n = int(std::lround(duration * 1000));
  for (int i = 0; i <= n; ++i) {
    const double t = i * 1e-3;
    in.poseTime.push_back(t);
    in.drillPosition.push_back(path(t));
    in.drillAxis.push_back({0, 0, 1});
    if (i % 5 == 0) {
      in.removalTime.push_back(t);
      in.removalSegment.push_back(0);
    }
  }
  in.segmentNames = {"Bone"};
  in.segmentCritical = {false};
  in.voxelVolumeMm3 = 0.001;
  return in;
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

#define VERIFY_NEAR(a, b, tol)                                                                   \
  QVERIFY2(near((a), (b), (tol)), qPrintable(QString("%1 = %2, expected %3 +- %4")               \
                                                 .arg(#a).arg((a), 0, 'g', 10).arg(b).arg(tol)))

}  // namespace

class TestSessionMetrics : public QObject {
  Q_OBJECT
 private slots:
  void straightLineAtConstantSpeed() {
    const auto m = computeSessionMetrics(sampled(2.0, [](double t) { return Vec3{20 * t, 5, -3}; }));
    VERIFY_NEAR(m.procedureTimeS, 2.0, 1e-12);
    VERIFY_NEAR(m.pathLengthMm, 40.0, 1e-9);
    VERIFY_NEAR(m.meanVelocityMmS, 20.0, 1e-6);
    VERIFY_NEAR(m.meanAccelerationMmS2, 0.0, 1e-6);
    VERIFY_NEAR(m.meanJerkMmS3, 0.0, 1e-3);
    QCOMPARE(m.strokeCount(), std::size_t(1));
    const StrokeMetrics& s = m.strokes[0];
    VERIFY_NEAR(s.startS, 0.0, 1e-12);
    VERIFY_NEAR(s.endS, 2.0, 1e-12);
    VERIFY_NEAR(s.pathLengthMm, 40.0, 1e-9);
    VERIFY_NEAR(s.meanVelocityMmS, 20.0, 1e-9);
    VERIFY_NEAR(s.meanCurvaturePerMm, 0.0, 1e-6);
    QCOMPARE(s.voxelsRemoved, std::size_t(401));
  }

  void circleHasCurvatureOneOverRadius() {
    const double r = 10, speed = 20, w = speed / r;  // one turn in pi seconds
    const auto m = computeSessionMetrics(sampled(kPi, [&](double t) {
      return Vec3{r * std::cos(w * t), r * std::sin(w * t), 0};
    }));
    // n samples of 1 ms: slightly more than one turn; chords shorten the arc by 2e-7.
    VERIFY_NEAR(m.pathLengthMm, speed * m.procedureTimeS, 1e-6 * 2 * kPi * r);
    VERIFY_NEAR(m.meanVelocityMmS, speed, 0.005 * speed);
    VERIFY_NEAR(m.meanAccelerationMmS2, speed * speed / r, 0.01 * speed * speed / r);  // v^2/R
    VERIFY_NEAR(m.meanJerkMmS3, speed * speed * speed / (r * r), 0.02 * 80);          // v^3/R^2
    QCOMPARE(m.strokeCount(), std::size_t(1));  // uniform curvature: no pivot
    VERIFY_NEAR(m.strokes[0].meanCurvaturePerMm, 1 / r, 0.02 / r);
  }

  void constantAccelerationFromRest() {
    const double a = 50;
    const auto m = computeSessionMetrics(sampled(2.0, [&](double t) { return Vec3{0.5 * a * t * t, 0, 0}; }));
    VERIFY_NEAR(m.pathLengthMm, 100.0, 1e-9);
    // The filtered series spans 4.5 ms .. 1994.5 ms (bin means): a (t0 + t1) / 2 = 49.975.
    VERIFY_NEAR(m.meanVelocityMmS, 49.975, 1e-6);
    VERIFY_NEAR(m.meanAccelerationMmS2, a, 1e-3 * a);
    VERIFY_NEAR(m.meanJerkMmS3, 0.0, 1e-3 * a);
    QCOMPARE(m.strokeCount(), std::size_t(1));
    VERIFY_NEAR(m.strokes[0].meanAccelerationMmS2, a, 1e-3 * a);
    VERIFY_NEAR(m.strokes[0].meanCurvaturePerMm, 0.0, 1e-6);
  }

  void backAndForthPivotsAtEachTurn() {
    // 20 mm out in 1 s, back, out again: two turns, three strokes.
    const auto tri = [](double t) {
      const double phase = std::fmod(t, 2.0);
      return Vec3{phase <= 1.0 ? 20 * phase : 20 * (2.0 - phase), 0, 0};
    };
    const auto m = computeSessionMetrics(sampled(3.0, tri));
    VERIFY_NEAR(m.pathLengthMm, 60.0, 1e-9);
    QCOMPARE(m.strokeCount(), std::size_t(3));
    VERIFY_NEAR(m.strokes[0].endS, 1.0, 0.03);
    VERIFY_NEAR(m.strokes[1].endS, 2.0, 0.03);
    double total = 0;
    std::size_t voxels = 0;
    for (const auto& s : m.strokes) {
      VERIFY_NEAR(s.pathLengthMm, 20.0, 0.6);
      VERIFY_NEAR(s.meanVelocityMmS, 20.0, 0.1);
      total += s.pathLengthMm;
      voxels += s.voxelsRemoved;
    }
    VERIFY_NEAR(total, 60.0, 1e-9);             // strokes tile the period exactly
    QCOMPARE(voxels, std::size_t(601));         // every removal in exactly one stroke
  }

  void sensorNoiseMakesNoStrokes() {
    // +-5 um of deterministic jitter (a haptic device's encoder noise) on the straight line.
    uint32_t seed = 12345;
    auto jitter = [&] {
      seed = seed * 1664525u + 1013904223u;
      return (double(seed >> 8) / double(1u << 24) - 0.5) * 0.01;
    };
    const auto m = computeSessionMetrics(sampled(2.0, [&](double t) {
      return Vec3{20 * t + jitter(), jitter(), jitter()};
    }));
    QCOMPARE(m.strokeCount(), std::size_t(1));
    VERIFY_NEAR(m.meanVelocityMmS, 20.0, 0.2);  // the 10 ms box filter averages the noise out
    QVERIFY(m.pathLengthMm > 40.0);              // the raw sum keeps it, by definition
  }

  void drillingTimeJoinsGapsBelowTwoTenths() {
    MetricsInput in = sampled(6.0, [](double t) { return Vec3{t, 0, 0}; });
    in.removalTime.clear();
    for (int i = 0; i <= 10; ++i) in.removalTime.push_back(0.1 * i);      // 0.1 s gaps: [0, 1]
    for (double t : {1.5, 1.69, 1.88}) in.removalTime.push_back(t);      // 0.19 s gaps: [1.5, 1.88]
    in.removalTime.push_back(3.0);                                        // isolated: 0 s
    for (double t : {4.0, 4.25}) in.removalTime.push_back(t);            // 0.25 s apart: 0 s
    for (int i = 0; i < 3; ++i) in.removalTime.push_back(5.0);           // one tick: 0 s
    in.removalSegment.assign(in.removalTime.size(), 0);
    const auto m = computeSessionMetrics(in);
    QCOMPARE(m.drillingPeriods.size(), std::size_t(2));
    VERIFY_NEAR(m.drillingTimeS, 1.0 + 0.38, 1e-9);
    VERIFY_NEAR(m.drillingPeriods[1].first, 1.5, 1e-12);
    VERIFY_NEAR(m.drillingPeriods[1].second, 1.88, 1e-12);
    QCOMPARE(m.strokeCount(), std::size_t(2));  // a straight line: one stroke per period
  }

  void removalPerSegmentIsNetOfRestorations() {
    MetricsInput in = sampled(1.0, [](double t) { return Vec3{t, 0, 0}; });
    in.segmentNames = {"Bone", "Facial nerve", "Sigmoid sinus"};
    in.segmentCritical = {false, true, true};
    in.voxelVolumeMm3 = 0.008;
    in.removalSegment.clear();
    in.removalTime.clear();
    auto remove = [&](int segment, int count) {
      for (int i = 0; i < count; ++i) {
        in.removalTime.push_back(0.001 * double(in.removalTime.size()));
        in.removalSegment.push_back(segment);
      }
    };
    remove(0, 100);
    remove(1, 5);
    remove(-1, 2);
    in.restorationTime.assign(15, 0.9);
    in.restorationSegment.assign(10, 0);
    in.restorationSegment.insert(in.restorationSegment.end(), 5, 1);
    in.warnings = 3;
    const auto m = computeSessionMetrics(in);
    QCOMPARE(m.removed.size(), std::size_t(4));
    QCOMPARE(m.removed[0].voxels, 90LL);
    VERIFY_NEAR(m.removed[0].volumeMm3, 0.72, 1e-12);
    QCOMPARE(m.removed[1].voxels, 0LL);
    QCOMPARE(m.removed[3].name, std::string("(unlabelled)"));
    QCOMPARE(m.removed[3].voxels, 2LL);
    VERIFY_NEAR(m.removedVolumeMm3, 92 * 0.008, 1e-12);
    QCOMPARE(m.criticalViolations, 5LL);  // undone, but the nerve was cut
    QCOMPARE(m.warnings, std::size_t(3));

    const QJsonObject j = QJsonDocument::fromJson(QByteArray::fromStdString(m.toJson())).object();
    const QJsonObject removed = j["removed"].toObject();
    QCOMPARE(removed.keys(), (QStringList{"(unlabelled)", "Bone"}));  // zero rows left out
    QCOMPARE(removed["Bone"].toObject()["voxels"].toInt(), 90);
    QCOMPARE(j["critical_violations"].toInt(), 5);
  }

  void burrTimeFractions() {
    MetricsInput in = sampled(10.0, [](double t) { return Vec3{t, 0, 0}; });
    in.burrChanges = {{0.0, Burr{4.0, BurrType::Cutting}},
                      {4.0, Burr{2.0, BurrType::Diamond}},
                      {7.0, Burr{4.0, BurrType::Cutting}}};
    const auto m = computeSessionMetrics(in);
    QCOMPARE(m.burrTimeFractions.size(), std::size_t(2));
    QCOMPARE(m.burrTimeFractions[0].first, std::string("4 mm cutting"));
    VERIFY_NEAR(m.burrTimeFractions[0].second, 0.7, 1e-12);
    QCOMPARE(m.burrTimeFractions[1].first, std::string("2 mm diamond"));
    VERIFY_NEAR(m.burrTimeFractions[1].second, 0.3, 1e-12);
  }

  void forceToAxisAngle_data() {
    QTest::addColumn<double>("fx");
    QTest::addColumn<double>("fz");
    QTest::addColumn<double>("angle");
    QTest::newRow("along the axis") << 0.0 << 2.0 << 0.0;
    QTest::newRow("against the axis") << 0.0 << -2.0 << 0.0;
    QTest::newRow("perpendicular") << 2.0 << 0.0 << 90.0;
    QTest::newRow("45 degrees") << std::sqrt(2.0) << std::sqrt(2.0) << 45.0;
  }
  void forceToAxisAngle() {
    QFETCH(double, fx);
    QFETCH(double, fz);
    QFETCH(double, angle);
    MetricsInput in = sampled(1.0, [](double t) { return Vec3{10 * t, 0, 0}; });
    in.forceTime = in.poseTime;
    in.force.assign(in.forceTime.size(), Vec3{fx, 0, fz});
    in.force[0] = {0, 0, 0};  // no contact: left out of the mean
    const auto m = computeSessionMetrics(in);
    VERIFY_NEAR(m.meanForceN, 2.0, 1e-12);
    VERIFY_NEAR(m.maxForceN, 2.0, 1e-12);
    QCOMPARE(m.strokeCount(), std::size_t(1));
    VERIFY_NEAR(m.strokes[0].meanForceN, 2.0, 1e-12);
    VERIFY_NEAR(m.strokes[0].meanForceAxisAngleDeg, angle, 1e-6);
  }

  void exportsJsonAndCsv() {
    MetricsInput in = sampled(1.0, [](double t) { return Vec3{10 * t, 0, 0}; });
    in.burrChanges = {{0.0, Burr{}}};
    const auto m = computeSessionMetrics(in);
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(m.toJson()));
    QVERIFY(doc.isObject());
    const QJsonObject j = doc.object();
    for (const char* key : {"procedure_time_s", "drilling_time_s", "path_length_mm", "mean_velocity_mm_s",
                            "mean_acceleration_mm_s2", "mean_jerk_mm_s3", "stroke_count", "strokes",
                            "mean_force_n", "max_force_n", "removed", "removed_volume_mm3",
                            "critical_violations", "warnings", "burr_time_fractions"})
      QVERIFY2(j.contains(key), key);
    QCOMPARE(j["stroke_count"].toInt(), 1);
    const QJsonObject stroke = j["strokes"].toArray()[0].toObject();
    QVERIFY(stroke["mean_force_n"].isNull());  // no force recorded: null, not NaN
    QCOMPARE(j["burr_time_fractions"].toObject()["4 mm cutting"].toDouble(), 1.0);

    const QStringList sections = QString::fromStdString(m.toCsv()).split("\n\n");
    QCOMPARE(sections.size(), 2);
    QVERIFY(sections[0].startsWith("metric,value\nprocedure_time_s,1\n"));
    const QStringList strokes = sections[1].trimmed().split('\n');
    QCOMPARE(strokes.size(), 2);  // header + one stroke
    QCOMPARE(strokes[0].split(',').size(), strokes[1].split(',').size());

    const std::string both = comparisonCsv({{"trainee, day 1", &m}, {"expert", &m}});
    QVERIFY(both.rfind("metric,\"trainee, day 1\",expert\n", 0) == 0);
    const QJsonObject cj = QJsonDocument::fromJson(QByteArray::fromStdString(comparisonJson({{"a", &m}}))).object();
    QCOMPARE(cj["sessions"].toArray()[0].toObject()["label"].toString(), QString("a"));
  }

  void emptyInputGivesZeros() {
    const auto m = computeSessionMetrics(MetricsInput{});
    QCOMPARE(m.procedureTimeS, 0.0);
    QCOMPARE(m.pathLengthMm, 0.0);
    QCOMPARE(m.strokeCount(), std::size_t(0));
    QVERIFY(QJsonDocument::fromJson(QByteArray::fromStdString(m.toJson())).isObject());
  }
};

QTEST_GUILESS_MAIN(TestSessionMetrics)
#include "test_session_metrics.moc"
