// The replay model, headless: a session recorded with the real simulation and recorder (a stroke
// undone in the middle) replays by incremental carving to exactly what removedMaskAt computes
// from scratch, at the end and after any scrubbing; the boxes it reports cover what changed; the
// pose, burr, force and events at a time; playback by real time and speed.
#include <QDir>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>
#include <random>

#include "ReplayFixtures.h"
#include "app/ReplayModel.h"
#include "io/replay/ReplayCarving.h"
#include "io/recording/SessionReader.h"

using namespace fivrs;

namespace {

std::vector<uint8_t> occupancyOf(const ReplayModel& m) {
  const auto& b = m.dataset()->occupancy->bytes();
  return {b.begin(), b.end()};
}

std::vector<uint8_t> expectedAt(const ReplayModel& m, const Dataset& anatomy, double t) {
  const auto d = drilledAnatomy(anatomy, recording::removedMaskAt(m.recording(), anatomy.geometry(), t));
  const auto& b = d->occupancy->bytes();
  return {b.begin(), b.end()};
}

bool inside(const VoxelBox& b, const Index3& ijk) {
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < b.lo[a] || ijk[a] > b.hi[a]) return false;
  return true;
}

sim::VoxelRemoval removal(double t, int i, uint64_t index) {
  sim::VoxelRemoval r;
  r.time = t;
  r.i = i;
  r.eventIndex = index;
  return r;
}

sim::VoxelRestoration restoration(double t, int i, uint64_t before) {
  sim::VoxelRestoration r;
  r.time = t;
  r.i = i;
  r.removalsBefore = before;
  return r;
}

}  // namespace

class TestReplayModel : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::shared_ptr<Dataset> anatomy_;
  QString rec_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    anatomy_ = test::writeBlockAnatomy(dir_.filePath("block.seg.nrrd").toStdString());
    rec_ = dir_.filePath("rec");
    test::RecordOptions o;
    o.folder = rec_.toStdString();
    test::recordSession(*anatomy_, o);
  }

  void loadsTheRecordingAndItsAnatomy() {
    ReplayModel m;
    QSignalSpy changed(&m, &ReplayModel::recordingChanged);
    m.load(rec_.toStdString());  // the anatomy is found next to the recording (its parent folder)
    QCOMPARE(changed.count(), 1);
    QVERIFY(m.hasRecording());
    QCOMPARE(m.recording().files.size(), std::size_t(3));  // 4.5 s in 2 s batches
    QVERIFY(m.recording().removals.size() > 100);
    QVERIFY2(!m.recording().restorations.empty(), "the undo at 2.2 s gave voxels back");
    QCOMPARE(m.carvingSteps(), m.recording().removals.size() + m.recording().restorations.size());
    QCOMPARE(m.duration(), m.recording().endTime());
    QVERIFY(std::abs(m.duration() - 4.5) < 1e-6);
    QCOMPARE(m.time(), 0.0);
    QVERIFY(!m.playing());
    QVERIFY(QString::fromStdString(m.dataset()->name).contains("(replay "));
    QCOMPARE(occupancyOf(m), expectedAt(m, *anatomy_, 0.0));
    // Given the anatomy: its own segment table and occupancy, the anatomy's labels (untouched).
    m.setRecording(m.recording(), anatomy_);
    QCOMPARE(changed.count(), 2);
    QVERIFY(m.dataset()->segmentation != anatomy_->segmentation);
    QCOMPARE(m.dataset()->segmentation->layerPtr(0), anatomy_->segmentation->layerPtr(0));
    QCOMPARE(m.dataset()->image, anatomy_->image);
    QVERIFY(!anatomy_->occupancy);
    m.setTime(m.duration());
    QCOMPARE(m.dataset()->segmentation->voxelCounts(), anatomy_->segmentation->voxelCounts());
  }

  void endEqualsTheFullReplayExactly() {
    ReplayModel m;
    m.load(rec_.toStdString());
    m.setTime(m.duration());
    QCOMPARE(m.time(), m.duration());
    QCOMPARE(occupancyOf(m), expectedAt(m, *anatomy_, std::numeric_limits<double>::infinity()));
    std::size_t removed = 0;
    for (uint8_t v : occupancyOf(m)) removed += v == 0;
    QVERIFY(removed > 0);
    QCOMPARE(m.removedVoxels(), removed);
  }

  void scrubbingAnyWayGivesTheFreshResult() {
    ReplayModel m;
    m.load(rec_.toStdString());
    const double mid = 2.0;  // after the first stroke, before its undo
    m.setTime(m.duration());
    m.setTime(0.0);
    QCOMPARE(occupancyOf(m), expectedAt(m, *anatomy_, 0.0));
    m.setTime(mid);
    QCOMPARE(occupancyOf(m), expectedAt(m, *anatomy_, mid));
    // The undo shows: fewer voxels gone just after it than just before.
    m.setTime(2.19);
    const std::size_t before = m.removedVoxels();
    m.setTime(2.21);
    QVERIFY2(m.removedVoxels() < before, qPrintable(QString("%1 -> %2").arg(before).arg(m.removedVoxels())));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> any(-0.5, m.duration() + 0.5);
    for (int n = 0; n < 25; ++n) {
      const double t = any(random);
      m.setTime(t);
      const double clamped = std::clamp(t, 0.0, m.duration());
      QCOMPARE(m.time(), clamped);
      QVERIFY2(occupancyOf(m) == expectedAt(m, *anatomy_, clamped), qPrintable(QString("at %1 s").arg(clamped)));
    }
  }

  void boxesCoverWhatChanged() {
    ReplayModel m;
    m.load(rec_.toStdString());
    const ImageGeometry& g = anatomy_->geometry();
    VoxelBox box;
    int boxes = 0;
    connect(&m, &ReplayModel::voxelsChanged, this, [&](const VoxelBox& b) { box.merge(b); ++boxes; });
    for (double t : {1.0, 0.5, 4.5, 2.21, 2.19, 3.0, 0.0}) {
      const std::vector<uint8_t> before = occupancyOf(m);
      box = VoxelBox{};
      boxes = 0;
      m.setTime(t);
      const std::vector<uint8_t> after = occupancyOf(m);
      bool changed = false;
      for (int k = 0; k < g.dims[2]; ++k)
        for (int j = 0; j < g.dims[1]; ++j)
          for (int i = 0; i < g.dims[0]; ++i)
            if (before[g.linearIndex(i, j, k)] != after[g.linearIndex(i, j, k)]) {
              changed = true;
              QVERIFY2(inside(box, {i, j, k}), qPrintable(QString("voxel %1 %2 %3 at %4 s").arg(i).arg(j).arg(k).arg(t)));
            }
      QVERIFY(boxes <= 1);
      if (changed) QVERIFY(!box.empty());
      // Not the whole grid for a small move: only the stroke's neighbourhood.
      if (changed) QVERIFY(box.voxelCount() < g.voxelCount());
    }
    box = VoxelBox{};
    boxes = 0;
    m.setTime(0.0);  // no move: nothing to redraw
    QCOMPARE(boxes, 0);
  }

  void carvesThroughTheWriterItIsGiven() {
    // The Recordings dock hands the model Document::editOccupancy: every step goes through it, on
    // the data set's own occupancy, and a new recording or clear() drops it.
    ReplayModel m;
    m.load(rec_.toStdString());
    int calls = 0;
    Volume* edited = nullptr;
    m.setOccupancyWriter([&](const std::function<VoxelBox(Volume&)>& edit) {
      ++calls;
      edited = m.dataset()->occupancy.get();
      edit(*m.dataset()->occupancy);
    });
    m.setTime(2.0);
    m.setTime(4.5);
    QCOMPARE(calls, 2);
    QCOMPARE(edited, m.dataset()->occupancy.get());
    QVERIFY(occupancyOf(m) == expectedAt(m, *anatomy_, 4.5));
    m.load(rec_.toStdString());
    m.setTime(1.0);
    QCOMPARE(calls, 2);  // the writer belonged to the previous data set
    QVERIFY(occupancyOf(m) == expectedAt(m, *anatomy_, 1.0));
  }

  void restorationsComeBeforeTheRemovalTheyPrecede() {
    // Voxel 3 removed (#0), given back after 1 removal, removed again (#1); voxel 5 removed (#2)
    // then reset after 3 removals. A restoration with removalsBefore == n precedes removal n.
    ImageGeometry g;
    g.dims = {8, 1, 1};
    auto anatomy = std::make_shared<Dataset>();
    anatomy->name = "line";
    anatomy->image = std::make_shared<Volume>(g, ScalarType::UInt8);
    recording::Recording rec;
    rec.meta.geometry = g;
    rec.meta.sessionId = "synthetic";
    rec.removals = {removal(1.0, 3, 0), removal(3.0, 3, 1), removal(3.0, 5, 2), removal(5.0, 99, 3)};
    rec.restorations = {restoration(2.0, 3, 1), restoration(4.0, 5, 3), restoration(4.0, 3, 3)};
    ReplayModel m;
    m.setRecording(rec, anatomy);
    QCOMPARE(m.duration(), 5.0);
    const uint8_t* occ = m.dataset()->occupancy->data<uint8_t>();
    for (double t : {0.5, 1.0, 2.5, 3.0, 4.0, 5.0, 3.0, 0.0, 2.0, 4.5}) {
      m.setTime(t);
      const std::vector<uint8_t> want = expectedAt(m, *anatomy, t);
      QVERIFY2(std::memcmp(occ, want.data(), want.size()) == 0, qPrintable(QString("at %1 s").arg(t)));
    }
    m.setTime(3.0);
    QCOMPARE(int(occ[3]), 0);
    QCOMPARE(int(occ[5]), 0);
    m.setTime(2.0);
    QCOMPARE(int(occ[3]), 255);
    QCOMPARE(m.removedVoxels(), std::size_t(0));
  }

  void poseBurrForceAndEventsAtATime() {
    ReplayModel m;
    m.load(rec_.toStdString());
    // The device follows the script: half way into the first stroke the goal is at x = 0.
    const auto goal = m.drillPoseAt(0.75);
    QVERIFY(goal);
    QVERIFY2(std::abs(goal->position[0] - 0.0) < 0.05, qPrintable(QString::number(goal->position[0])));
    QVERIFY(std::abs(goal->axis()[0] + 1.0) < 1e-6);
    const auto burr = m.burrPoseAt(0.75);
    QVERIFY(burr);
    QVERIFY(burr->position[0] <= goal->position[0] + 1e-6);  // the proxy lags behind in bone
    QCOMPARE(m.burrAt(0.0), (sim::Burr{2.0, sim::BurrType::Cutting}));
    QCOMPARE(m.burrAt(m.duration()), (sim::Burr{4.0, sim::BurrType::Diamond}));
    QVERIFY(m.drillOnAt(1.0));
    QVERIFY(!m.drillOnAt(2.2));
    QVERIFY(m.drillOnAt(3.0));
    const Vec3 f = m.forceAt(1.0);  // cutting: the bone pushes back
    QVERIFY(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) > 0.01);
    QCOMPARE(m.eventCountAt(-1.0), std::size_t(0));
    QCOMPARE(m.eventCountAt(m.duration()), m.recording().events.size());
    bool warned = false;
    for (const auto& e : m.recording().events)
      if (e.kind == "warning_enter") {
        warned = true;
        const auto w = m.warningsAt(e.time);
        QVERIFY(std::find(w.begin(), w.end(), e.value) != w.end());
      }
    QVERIFY2(warned, "the second stroke passes near the nerve");
    QVERIFY(m.warningsAt(0.0).empty());
    const std::vector<QPointF> series = m.forceMagnitudeSeries(100);
    QVERIFY(series.size() <= 100 && series.size() >= 90);
    for (std::size_t i = 1; i < series.size(); ++i) QVERIFY(series[i].x() > series[i - 1].x());
  }

  void playsByRealTimeAndSpeed() {
    ReplayModel m;
    m.load(rec_.toStdString());
    m.setSpeed(100);
    QCOMPARE(m.speed(), ReplayModel::kMaxSpeed);
    m.setSpeed(0.01);
    QCOMPARE(m.speed(), ReplayModel::kMinSpeed);
    m.setSpeed(4);
    QSignalSpy playing(&m, &ReplayModel::playingChanged);
    m.play();
    QVERIFY(m.playing());
    QTest::qWait(250);
    m.pause();
    QCOMPARE(playing.count(), 2);
    const double t = m.time();
    QVERIFY2(t > 0.4 && t < 2.5, qPrintable(QString::number(t)));  // ~1 s; loose for a loaded machine
    QCOMPARE(occupancyOf(m), expectedAt(m, *anatomy_, t));
    QTest::qWait(50);
    QCOMPARE(m.time(), t);  // paused stays
    // It stops by itself at the end, and plays again from the start.
    m.setSpeed(8);
    m.setTime(m.duration() - 0.2);
    m.play();
    QTRY_VERIFY_WITH_TIMEOUT(!m.playing(), 3000);
    QCOMPARE(m.time(), m.duration());
    m.play();
    QVERIFY(m.time() < 1.0);
    m.pause();
  }

  void badInputIsAClearError() {
    ReplayModel m;
    const std::string missing = QDir(dir_.path()).filePath("nothing-here").toStdString();
    try {
      m.load(missing);
      QFAIL("no exception");
    } catch (const std::runtime_error& e) {
      QVERIFY2(QString(e.what()).contains("nothing-here"), e.what());
    }
    QVERIFY(!m.hasRecording());
    m.setTime(1.0);  // harmless without a recording
    m.play();
    QVERIFY(!m.playing());
    // Another grid: refused, the current replay stays as it was.
    m.load(rec_.toStdString());
    m.setTime(1.0);
    auto other = test::makeBlock(5.0, 0.25);
    try {
      m.setRecording(m.recording(), other);
      QFAIL("no exception");
    } catch (const std::runtime_error& e) {
      QVERIFY2(QString(e.what()).contains("grid"), e.what());
    }
    QCOMPARE(m.time(), 1.0);
    QCOMPARE(occupancyOf(m), expectedAt(m, *anatomy_, 1.0));
  }
};

QTEST_GUILESS_MAIN(TestReplayModel)
#include "test_replay_model.moc"
