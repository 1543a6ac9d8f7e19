// SCENARIO.json: what INTERFACES.md says about interpolation, and clear errors on bad files.
#include <QtTest>

#include "sim/Scenario.h"

using namespace fivrs::sim;
using fivrs::Vec3;

class TestScenario : public QObject {
  Q_OBJECT
 private slots:
  void positionsAndSpeedInterpolateCommandsHold() {
    const Scenario s = parseScenario(R"({"rate_hz": 500, "waypoints": [
      {"t": 0, "tip": [0, 0, 0], "axis": [0, 0, 1], "drill_on": true, "burr_mm": 4, "burr_type": "cutting", "speed": 1},
      {"t": 2, "tip": [10, 0, 0], "drill_on": false, "burr_mm": 2, "burr_type": "diamond", "speed": 0}]})");
    QCOMPARE(s.rateHz, 500.0);
    Burr burr;
    const DrillInput mid = s.inputAt(1.0, &burr);
    QCOMPARE(mid.goal.position[0], 5.0);
    QCOMPARE(mid.speed, 0.5);
    QVERIFY(mid.drillOn);                 // held from the first waypoint
    QCOMPARE(burr.diameterMm, 4.0);
    const DrillInput end = s.inputAt(2.0, &burr);
    QVERIFY(!end.drillOn);
    QCOMPARE(burr.diameterMm, 2.0);
    QCOMPARE(burr.type, BurrType::Diamond);
    const Vec3 axis = mid.goal.axis();
    QVERIFY(std::abs(axis[2] - 1.0) < 1e-12);
    QCOMPARE(s.duration(), 2.0);
  }

  void axisBecomesTheDrillOrientation() {
    const Pose p = Pose::fromTipAndAxis({1, 2, 3}, {-1, 0, 0});
    const Vec3 a = p.axis();
    QVERIFY(std::abs(a[0] + 1) < 1e-12 && std::abs(a[1]) < 1e-12 && std::abs(a[2]) < 1e-12);
    const Vec3 down = Pose::fromTipAndAxis({0, 0, 0}, {0, 0, -1}).axis();
    QVERIFY(std::abs(down[2] + 1) < 1e-12);
  }

  void badScenariosSayWhatIsWrong() {
    const std::pair<const char*, const char*> cases[] = {
        {"not json", "not valid JSON"},
        {R"({"waypoints": []})", "non-empty"},
        {R"({"waypoints": [{"tip": [0,0,0]}]})", "\"t\""},
        {R"({"waypoints": [{"t": 0, "tip": [0,0]}]})", "tip"},
        {R"({"waypoints": [{"t": 1, "tip": [0,0,0]}, {"t": 0.5}]})", "must not decrease"},
        {R"({"waypoints": [{"t": 0, "tip": [0,0,0], "burr_type": "steel"}]})", "burr_type"},
        {R"({"waypoints": [{"t": 0, "tip": [0,0,0], "speed": 2}]})", "speed"},
        {R"({"waypoints": [{"t": 0, "tip": [0,0,0], "burr_mm": -1}]})", "burr_mm"},
        {R"({"rate_hz": 5, "waypoints": [{"t": 0, "tip": [0,0,0]}]})", "rate_hz"},
    };
    for (const auto& [text, expected] : cases) {
      try {
        parseScenario(text);
        QFAIL(qPrintable(QString("accepted: ") + text));
      } catch (const std::runtime_error& e) {
        QVERIFY2(QString(e.what()).contains(expected), e.what());
      }
    }
    try {
      loadScenario("/nonexistent/s.json");
      QFAIL("missing file accepted");
    } catch (const std::runtime_error& e) {
      QVERIFY(QString(e.what()).contains("/nonexistent/s.json"));
    }
  }
};

QTEST_GUILESS_MAIN(TestScenario)
#include "test_scenario.moc"
