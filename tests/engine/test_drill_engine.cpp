// The drilling engine every front starts: it refuses what cannot be drilled with a message; a
// scripted session with a recording replays to exactly the engine's own result; in real time,
// input that stops coming turns the drill off, commands reach the loop, and the recording can end
// while drilling goes on.
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <vector>

#include "engine/DrillEngine.h"
#include "io/recording/SessionReader.h"
#include "io/replay/ReplayCarving.h"
#include "sim/DrillFixtures.h"
#include "sim/DrillSimulation.h"

using namespace fivrs;
using namespace fivrs::engine;

namespace {
// A stroke along +x into the block's face x = 0 at y = z = 4, then a dwell with the drill off.
sim::Scenario stroke() {
  sim::Scenario s;
  auto w = [](double t, double x, bool on) {
    sim::Waypoint p;
    p.t = t;
    p.tip = {x, 4, 4};
    p.axis = {-1, 0, 0};
    p.drillOn = on;
    p.speed = on ? 1.0 : 0.0;
    p.burr = {2.0, sim::BurrType::Cutting};
    return p;
  };
  s.waypoints = {w(0, -3, true), w(1.5, 3, true), w(2.0, 3, false)};
  return s;
}

// The events a channel delivered so far, kept across polls.
struct EventLog {
  std::vector<sim::SimEventKind> kinds;
  bool saw(sim::SimulationChannel& channel, sim::SimEventKind kind) {
    sim::SimEvent e;
    while (channel.events()->pop(e)) kinds.push_back(e.kind);
    return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
  }
};
}  // namespace

class TestDrillEngine : public QObject {
  Q_OBJECT
 private slots:
  void refusesWhatCannotBeDrilled() {
    std::string error;
    QVERIFY(!DrillEngine::create(nullptr, {}, &error));
    QVERIFY2(error.find("open a data set") != std::string::npos, error.c_str());
    auto plain = test::makeBlock(4.0, 0.5);
    plain->segmentation.reset();
    plain->image = std::make_shared<Volume>(plain->geometry(), ScalarType::Int16);
    plain->name = "plain CT";
    QVERIFY(!DrillEngine::create(plain, {}, &error));
    QVERIFY2(error.find("'plain CT' cannot be drilled") != std::string::npos && error.find("Hounsfield") != std::string::npos,
             error.c_str());
  }

  void aPlainCtIsDrilledFromItsDensities() {
    // The same stroke into an 8 mm CT cube of cancellous (500 HU) and of dense bone (2000 HU):
    // both drill, the denser less; no critical structure is known; an MR is refused, saying why.
    auto ctBlock = [](int16_t hu) {
      auto d = test::makeBlock(8.0, 0.2);
      d->segmentation.reset();
      d->image = std::make_shared<Volume>(d->geometry(), ScalarType::Int16);
      std::fill_n(d->image->data<int16_t>(), d->geometry().voxelCount(), hu);
      d->modality = "CT";
      d->name = "CT block";
      return d;
    };
    double removed[2] = {0, 0};
    for (int dense : {0, 1}) {
      std::string error;
      auto engine = DrillEngine::create(ctBlock(dense ? 2000 : 500), {}, &error);
      QVERIFY2(engine, error.c_str());
      QVERIFY(engine->drilledFromCt());
      QVERIFY(!engine->knowsCriticalStructures());
      QCOMPARE(engine->anatomy().segmentation->segments().size(), std::size_t(1));
      const sim::ScenarioRunSummary summary = engine->runScenario(stroke(), sim::Pacing::AsFastAsPossible);
      QCOMPARE(summary.warnings, 0);
      removed[dense] = summary.removedVolumeMm3;
      const auto drilled = engine->drilledAnatomy();
      QVERIFY(drilled && drilled->segmentation);
    }
    QVERIFY2(removed[1] > 0.5 && removed[0] > removed[1] * 1.2,
             qPrintable(QString("cancellous %1 mm3, dense %2 mm3").arg(removed[0]).arg(removed[1])));
    auto mr = ctBlock(300);
    mr->modality = "MR";
    std::string error;
    QVERIFY(!DrillEngine::create(mr, {}, &error));
    QVERIFY2(error.find("'CT block' cannot be drilled") != std::string::npos && error.find("MR, not CT") != std::string::npos,
             error.c_str());
    // A segmented anatomy knows its critical structures (the block's nerve).
    auto block = test::makeBlock(4.0, 0.5);
    auto segmented = DrillEngine::create(block, {}, &error);
    QVERIFY(segmented && !segmented->drilledFromCt() && segmented->knowsCriticalStructures());
  }

  void aRecordedScenarioReplaysToTheEnginesResult() {
    QTemporaryDir dir;
    auto block = test::makeBlock(8.0, 0.2);
    std::string error;
    auto engine = DrillEngine::create(block, {}, &error);
    QVERIFY2(engine, error.c_str());
    recording::RecorderOptions ro;
    ro.folder = dir.filePath("rec").toStdString();
    QVERIFY2(engine->startRecording(ro, "p01", &error), error.c_str());
    const sim::ScenarioRunSummary summary = engine->runScenario(stroke(), sim::Pacing::AsFastAsPossible);
    QVERIFY(summary.removedVolumeMm3 > 5.0);
    engine->stopRecording();
    QVERIFY(engine->recordingError().empty());
    QCOMPARE(engine->recordedFiles().size(), std::size_t(1));

    const recording::Recording rec = recording::readRecording(ro.folder);
    QCOMPARE(QString::fromStdString(rec.meta.participant), QString("p01"));
    const std::vector<uint8_t> replayed = recording::removedMaskAt(rec, block->geometry());
    QVERIFY(replayed == engine->simulation().removedMask());
    const auto drilled = engine->drilledAnatomy();
    QVERIFY(drilled);
    std::size_t cleared = 0;
    for (std::size_t v = 0; v < replayed.size(); ++v) cleared += drilled->segmentation->layer(0).data<uint8_t>()[v] == 0;
    QCOMPARE(uint64_t(cleared), engine->simulation().removalEvents());
  }

  void realTimeLoopObeysTheRules() {
    QTemporaryDir dir;
    auto block = test::makeBlock(8.0, 0.2);
    auto engine = DrillEngine::create(block);
    QVERIFY(engine);
    auto channel = engine->addChannel();
    recording::RecorderOptions ro;
    ro.folder = dir.filePath("live").toStdString();
    QVERIFY(engine->startRecording(ro, "p02"));
    sim::LatestValue<sim::DrillInput> input;
    RealTimeIo io;
    io.input = &input;
    std::atomic<int> forceCalls{0};
    io.force = [&forceCalls](const Vec3&) { forceCalls.fetch_add(1, std::memory_order_relaxed); };
    input.write(test::inputAt({-3, 4, 4}, {-1, 0, 0}, true));  // once, never again
    engine->start(std::move(io));
    QVERIFY(engine->running());
    QVERIFY(!engine->drilledAnatomy());  // the haptic thread owns the occupancy now
    // The drill came on, then the input went stale (0.25 s) and it went off.
    EventLog log;
    QTRY_VERIFY_WITH_TIMEOUT(log.saw(*channel, sim::SimEventKind::DrillOff), 5000);
    QVERIFY(log.saw(*channel, sim::SimEventKind::DrillOn));
    QVERIFY(engine->ticks() >= 250);  // not before the input was a quarter second old
    // A command reaches the loop between ticks.
    engine->setBurr({6.0, sim::BurrType::Diamond});
    log.kinds.clear();
    QTRY_VERIFY_WITH_TIMEOUT(log.saw(*channel, sim::SimEventKind::BurrChange), 5000);
    // The recording ends cleanly while the loop goes on.
    engine->stopRecording();
    QVERIFY(!engine->recorder());
    const uint64_t ticks = engine->ticks();
    QTRY_VERIFY_WITH_TIMEOUT(engine->ticks() > ticks + 20, 5000);
    QVERIFY(forceCalls.load() > 20);  // every tick's force went out
    engine->stop();
    QVERIFY(!engine->running());
    const recording::Recording rec = recording::readRecording(ro.folder);
    QVERIFY(rec.warnings.empty());  // closed, not interrupted
    QVERIFY(!rec.drillPoses.empty());
    QVERIFY(engine->drilledAnatomy());
  }
};

QTEST_GUILESS_MAIN(TestDrillEngine)
#include "test_drill_engine.moc"
