// The segment editor's logic: segment operations, the masking rule across layers, undo/redo to
// the exact bytes, the history's memory bound, and the worker-thread runner's progress and cancel.
#include <QtTest>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "EditorFixtures.h"
#include "editor/BrushEffect.h"
#include "editor/EffectRunner.h"
#include "editor/FillBetweenSlicesEffect.h"
#include "editor/IslandsEffect.h"
#include "editor/LogicalEffect.h"
#include "editor/MarginEffect.h"
#include "editor/SmoothingEffect.h"
#include "editor/SegmentEditor.h"
#include "editor/ThresholdEffect.h"

using namespace editortest;
using namespace fivrs::editor;

class TestEditorHistory : public QObject {
  Q_OBJECT
 private slots:
  void addRemoveRenameRecolour();
  void newLabelsAvoidOrphansAndFullLayers();
  void overwriteAllTakesFromEveryLayer();
  void overwriteNoneTakesOnlyFreeVoxels();
  void patchesCoverOnlyWhatChangedPerLayer();
  void undoRedoRestoreTheExactBytes();
  void everyEffectIsUndoable();
  void stepsKeepOnlyTheChangedBox();
  void historyHasAMemoryBound();
  void runnerReportsProgressAndCommits();
  void cancelChangesNothing();
  void cancelAbortsAnItkFilter();
  void failureIsReported();
};

namespace {

struct Snapshot {
  std::vector<std::vector<uint8_t>> layers;
  std::vector<Segment> segments;
  bool operator==(const Snapshot& o) const {
    if (layers != o.layers || segments.size() != o.segments.size()) return false;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const Segment &a = segments[i], &b = o.segments[i];
      if (a.id != b.id || a.name != b.name || a.labelValue != b.labelValue || a.layer != b.layer || !(a.color == b.color))
        return false;
    }
    return true;
  }
};

Snapshot snapshot(const Segmentation& s) {
  Snapshot out;
  for (int l = 0; l < s.layerCount(); ++l) out.layers.push_back(s.layer(l).bytes());
  out.segments = s.segments();
  return out;
}

std::shared_ptr<Volume> rampImage(const ImageGeometry& g) {
  auto v = std::make_shared<Volume>(g, ScalarType::Int16);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) v->data<int16_t>()[g.linearIndex(i, j, k)] = static_cast<int16_t>(i * 10);
  return v;
}

// An effect that steps slowly and checks for cancel at each step (a long effect, deterministic).
class SlowEffect : public Effect {
 public:
  explicit SlowEffect(std::atomic<int>* steps) : steps_(steps) {}
  std::string describe() const override { return "slow"; }
  EffectResult apply(const EffectInput& in, const Progress& progress) const override {
    EffectResult out{in.segment, {}};
    for (int s = 1; s <= 200; ++s) {
      out.segment.set(std::size_t(s), true);
      ++*steps_;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      progress.set(s / 200.0);
    }
    return out;
  }

 private:
  std::atomic<int>* steps_;
};

class FailingEffect : public Effect {
 public:
  std::string describe() const override { return "failing"; }
  EffectResult apply(const EffectInput&, const Progress&) const override { throw std::invalid_argument("no good"); }
};

}  // namespace

void TestEditorHistory::addRemoveRenameRecolour() {
  const ImageGeometry g = grid({10, 10, 10}, {1, 1, 1});
  SegmentEditor ed(std::make_shared<Segmentation>(g, 1), rampImage(g));
  const Snapshot empty = snapshot(ed.segmentation());
  const int a = ed.addSegment("bone");
  const int b = ed.addSegment();
  QCOMPARE(ed.segmentation().segments()[a].id, std::string("Segment_1"));
  QCOMPARE(ed.segmentation().segments()[b].name, std::string("Segment_2"));
  QCOMPARE(ed.segmentation().segments()[a].labelValue, 1);
  QCOMPARE(ed.segmentation().segments()[b].labelValue, 2);
  QVERIFY(!(ed.segmentation().segments()[a].color == ed.segmentation().segments()[b].color));
  const int nerve = ed.addSegment("Facial nerve", Color{1, 1, 0});
  QVERIFY(ed.segmentation().segments()[nerve].critical);
  QVERIFY(ed.segmentation().segments()[nerve].color == (Color{1, 1, 0}));
  QCOMPARE(ed.findSegment("bone"), a);
  QCOMPARE(ed.findSegment("Segment_2"), b);
  QCOMPARE(ed.findSegment("nothing"), -1);

  QVERIFY(ed.apply(a, std::make_shared<ThresholdEffect>(50, 1000)));  // i >= 5: 500 voxels
  QCOMPARE(ed.segmentation().voxelCounts()[a], std::size_t(500));
  ed.renameSegment(a, "mastoid");
  ed.recolourSegment(a, {0.1, 0.2, 0.3});
  QCOMPARE(ed.segmentation().segments()[a].name, std::string("mastoid"));
  const Snapshot beforeRemove = snapshot(ed.segmentation());
  ed.removeSegment(a);
  QCOMPARE(ed.segmentation().segments().size(), std::size_t(2));
  QCOMPARE(std::count(ed.segmentation().layer(0).bytes().begin(), ed.segmentation().layer(0).bytes().end(), 1), 0L);
  // Ids are never reused while the segment exists; a freed one may come back.
  QCOMPARE(ed.segmentation().segments()[ed.addSegment("again")].id, std::string("Segment_1"));
  QVERIFY(ed.undo());
  QVERIFY(ed.undo());
  QVERIFY(snapshot(ed.segmentation()) == beforeRemove);
  QCOMPARE(ed.history().undoLabel(), std::string("recolour mastoid"));
  while (ed.undo()) {}
  QVERIFY(snapshot(ed.segmentation()) == empty);
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ed.renameSegment(0, ""));
}

void TestEditorHistory::newLabelsAvoidOrphansAndFullLayers() {
  const ImageGeometry g = grid({4, 4, 4}, {1, 1, 1});
  auto seg = std::make_shared<Segmentation>(g, 1);
  seg->layer(0).bytes()[5] = 1;  // a label no segment names
  SegmentEditor ed(seg, nullptr);
  const int first = ed.addSegment("a");
  QCOMPARE(ed.segmentation().segments()[first].labelValue, 2);
  QCOMPARE(ed.segmentation().voxelCounts()[first], std::size_t(0));
  // Fill layer 0's labels: the next segment opens layer 1, and undo closes it again.
  for (int n = 0; n < 253; ++n) ed.addSegment();
  QCOMPARE(ed.segmentation().layerCount(), 1);
  const int next = ed.addSegment("on layer 1");
  QCOMPARE(ed.segmentation().layerCount(), 2);
  QCOMPARE(ed.segmentation().segments()[next].layer, 1);
  QCOMPARE(ed.segmentation().segments()[next].labelValue, 1);
  QVERIFY(ed.undo());
  QCOMPARE(ed.segmentation().layerCount(), 1);
  QVERIFY(ed.redo());
  QCOMPARE(ed.segmentation().layerCount(), 2);
}

// Segments A (layer 0, label 1), B (layer 0, label 2), C (layer 1, label 1) overlapping A.
static std::shared_ptr<Segmentation> threeSegments(const ImageGeometry& g) {
  auto s = std::make_shared<Segmentation>(g, 2);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        const std::size_t n = g.linearIndex(i, j, k);
        if (i < 4) s->layer(0).bytes()[n] = 1;
        else if (i >= 6) s->layer(0).bytes()[n] = 2;
        if (i >= 2 && i < 8 && j < 5) s->layer(1).bytes()[n] = 1;
      }
  s->segments() = {{"A", "A", 1, 0, {1, 0, 0}}, {"B", "B", 2, 0, {0, 1, 0}}, {"C", "C", 1, 1, {0, 0, 1}}};
  return s;
}

void TestEditorHistory::overwriteAllTakesFromEveryLayer() {
  const ImageGeometry g = grid({10, 10, 10}, {1, 1, 1});
  SegmentEditor ed(threeSegments(g), rampImage(g));
  QCOMPARE(ed.overwriteMode(), OverwriteMode::All);
  const int d = ed.addSegment("D");  // layer 0, label 3
  // D takes the slab i in [3, 6]: from A (i = 3), B (i = 6) and C (i in 3..6, j < 5). The result
  // is committed directly, as the runner's owner does.
  const PreparedEdit edit = ed.prepare(d, std::make_shared<ThresholdEffect>(0, 0));
  QVERIFY(ed.commit(edit, {block(g, {3, 0, 0}, {6, 9, 9}), {}}));
  const auto counts = ed.segmentation().voxelCounts();
  QCOMPARE(counts[0], std::size_t(300));       // A: i 0..2
  QCOMPARE(counts[1], std::size_t(300));       // B: i 7..9
  QCOMPARE(counts[2], std::size_t(2 * 5 * 10));   // C: i in {2, 7}, j < 5
  QCOMPARE(counts[3], std::size_t(400));       // D
  // Removing voxels from D frees them (no one gets them back).
  QVERIFY(ed.commit(ed.prepare(d, std::make_shared<ThresholdEffect>(0, 0)), {block(g, {4, 0, 0}, {5, 9, 9}), {}}));
  QCOMPARE(ed.segmentation().voxelCounts()[3], std::size_t(200));
  QCOMPARE(ed.segmentation().layer(0).bytes()[g.linearIndex(3, 0, 0)], uint8_t(0));
}

void TestEditorHistory::overwriteNoneTakesOnlyFreeVoxels() {
  const ImageGeometry g = grid({10, 10, 10}, {1, 1, 1});
  auto seg = threeSegments(g);
  const auto countsBefore = seg->voxelCounts();
  SegmentEditor ed(seg, rampImage(g));
  ed.setOverwriteMode(OverwriteMode::None);
  const int d = ed.addSegment("D");
  QVERIFY(ed.commit(ed.prepare(d, std::make_shared<ThresholdEffect>(0, 0)), {block(g, {3, 0, 0}, {6, 9, 9}), {}}));
  const auto counts = ed.segmentation().voxelCounts();
  for (int s = 0; s < 3; ++s) QCOMPARE(counts[s], countsBefore[s]);
  // Free in the slab: i in {4, 5} where C is absent (j >= 5): 2 * 5 * 10.
  QCOMPARE(counts[3], std::size_t(100));
  // The masking also applies to an effect's own result (paint over A keeps A).
  const Vec3 p = g.indexToPhysical({1, 1, 1});
  QVERIFY(!ed.apply(d, std::make_shared<BrushEffect>(BrushMode::Paint, std::vector<Vec3>{p}, 2)));
}

void TestEditorHistory::patchesCoverOnlyWhatChangedPerLayer() {
  const ImageGeometry g = grid({10, 10, 10}, {1, 1, 1});
  auto seg = threeSegments(g);
  const Segmentation original = *seg;
  // A (layer 0) takes i in [3, 6]: layer 0 changes there, layer 1 (C) only where j < 5.
  const auto patches = writeSegmentMask(*seg, 0, block(g, {0, 0, 0}, {6, 9, 9}), OverwriteMode::All);
  QCOMPARE(patches.size(), std::size_t(2));
  QCOMPARE(patches[0].layer, 0);
  QVERIFY(patches[0].box == (VoxelBox{{4, 0, 0}, {6, 9, 9}}));  // i = 3 was A's already
  QCOMPARE(patches[1].layer, 1);
  // C loses only the voxels A newly takes (i 4..6, j < 5); where they already overlapped, at
  // i = 2, 3, nothing changes.
  QVERIFY(patches[1].box == (VoxelBox{{4, 0, 0}, {6, 4, 9}}));
  QCOMPARE(patches[1].before.size(), patches[1].box.voxelCount());
  // Undoing the patches restores the original bytes on both layers.
  for (auto p = patches.rbegin(); p != patches.rend(); ++p) applyPatch(*seg, *p, false);
  for (int l = 0; l < 2; ++l) QVERIFY(seg->layer(l).bytes() == original.layer(l).bytes());
}

void TestEditorHistory::undoRedoRestoreTheExactBytes() {
  const ImageGeometry g = grid({30, 20, 16}, {0.5, 0.5, 1.0});
  SegmentEditor ed(threeSegments(g), rampImage(g));
  std::vector<Snapshot> states{snapshot(ed.segmentation())};
  const int d = ed.addSegment("D");
  states.push_back(snapshot(ed.segmentation()));
  ed.apply(d, std::make_shared<ThresholdEffect>(120, 200));
  states.push_back(snapshot(ed.segmentation()));
  ed.apply(d, std::make_shared<BrushEffect>(BrushMode::Paint, std::vector<Vec3>{g.indexToPhysical({2, 15, 8})}, 4));  // apart from the slab
  states.push_back(snapshot(ed.segmentation()));
  ed.apply(d, std::make_shared<MarginEffect>(1.0));
  states.push_back(snapshot(ed.segmentation()));
  ed.apply(d, std::make_shared<IslandsEffect>(IslandsMode::Split, 0));  // adds a segment
  states.push_back(snapshot(ed.segmentation()));
  QCOMPARE(ed.segmentation().segments().size(), std::size_t(5));
  ed.apply(1, std::make_shared<LogicalEffect>(LogicalOperation::Add, "D"));  // B takes D's voxels
  states.push_back(snapshot(ed.segmentation()));
  ed.removeSegment(2);
  states.push_back(snapshot(ed.segmentation()));
  for (std::size_t i = 1; i < states.size(); ++i) QVERIFY2(!(states[i] == states[i - 1]), qPrintable(QString::number(i)));
  for (std::size_t i = states.size() - 1; i > 0; --i) {
    QVERIFY(ed.undo());
    QVERIFY2(snapshot(ed.segmentation()) == states[i - 1], qPrintable(QString("undo to %1").arg(i - 1)));
  }
  QVERIFY(!ed.undo());
  for (std::size_t i = 1; i < states.size(); ++i) {
    QVERIFY(ed.redo());
    QVERIFY2(snapshot(ed.segmentation()) == states[i], qPrintable(QString("redo to %1").arg(i)));
  }
  QVERIFY(!ed.redo());
  // A new edit after undo drops the redo steps.
  ed.undo();
  ed.renameSegment(0, "new");
  QVERIFY(!ed.history().canRedo());
}

void TestEditorHistory::everyEffectIsUndoable() {
  const ImageGeometry g = grid({24, 24, 12}, {1, 1, 1});
  // The edited segment: two squares on slices 2 and 8 (fill has slices 3..7 to fill), a block
  // above them with a spike and a hole, three islands (median, opening, closing and islands have
  // something to change); B to combine with, on a second layer.
  BinaryMask a = unite(block(g, {4, 4, 2}, {11, 11, 2}), block(g, {4, 4, 8}, {11, 11, 8}));
  a = unite(a, block(g, {15, 15, 9}, {19, 19, 11}));
  a.set(20, 17, 10, true);
  a.set(17, 17, 10, false);  // a hole for closing to fill
  const BinaryMask b = block(g, {8, 8, 0}, {16, 16, 11});
  std::shared_ptr<const Effect> effects[] = {
      std::make_shared<ThresholdEffect>(100, 150),
      std::make_shared<BrushEffect>(BrushMode::Paint, std::vector<Vec3>{g.indexToPhysical({2, 20, 10})}, 3),
      std::make_shared<BrushEffect>(BrushMode::Erase, std::vector<Vec3>{g.indexToPhysical({17, 17, 10})}, 3),
      std::make_shared<IslandsEffect>(IslandsMode::KeepLargest),
      std::make_shared<IslandsEffect>(IslandsMode::RemoveSmaller, 65),  // the 64-voxel squares go
      std::make_shared<IslandsEffect>(IslandsMode::Split, 0),
      std::make_shared<MarginEffect>(1.5),
      std::make_shared<MarginEffect>(-1),
      std::make_shared<SmoothingEffect>(SmoothingMethod::Median, 3),
      std::make_shared<SmoothingEffect>(SmoothingMethod::Opening, 3),
      std::make_shared<SmoothingEffect>(SmoothingMethod::Closing, 5),
      std::make_shared<LogicalEffect>(LogicalOperation::Copy, "s2"),
      std::make_shared<LogicalEffect>(LogicalOperation::Add, "s2"),
      std::make_shared<LogicalEffect>(LogicalOperation::Subtract, "s2"),
      std::make_shared<LogicalEffect>(LogicalOperation::Intersect, "s2"),
      std::make_shared<FillBetweenSlicesEffect>(),
  };
  for (const auto& effect : effects) {
    // B on a second layer, overlapping A, so subtract and intersect have voxels to act on.
    auto seg = segmentationOf(g, {&a});
    seg->addLayer();
    for (std::size_t n = 0; n < b.size(); ++n) seg->layer(1).bytes()[n] = b.at(n) ? 1 : 0;
    seg->segments().push_back({"Segment_2", "s2", 1, 1, {0, 1, 0}});
    SegmentEditor ed(seg, rampImage(g));
    const Snapshot before = snapshot(ed.segmentation());
    QVERIFY2(ed.apply(0, effect), effect->describe().c_str());
    const Snapshot after = snapshot(ed.segmentation());
    QVERIFY2(!(after == before), effect->describe().c_str());
    QVERIFY(ed.undo());
    QVERIFY2(snapshot(ed.segmentation()) == before, effect->describe().c_str());
    QVERIFY(ed.redo());
    QVERIFY2(snapshot(ed.segmentation()) == after, effect->describe().c_str());
  }
}

void TestEditorHistory::stepsKeepOnlyTheChangedBox() {
  const ImageGeometry g = grid({100, 100, 100}, {0.5, 0.5, 0.5});
  SegmentEditor ed(std::make_shared<Segmentation>(g, 1), nullptr);
  const int s = ed.addSegment("s");
  const std::size_t before = ed.history().bytes();
  ed.apply(s, std::make_shared<BrushEffect>(BrushMode::Paint, std::vector<Vec3>{g.indexToPhysical({50, 50, 50})}, 3));
  // A 3 mm sphere spans 7 voxels per axis: before + after of that box, not of the 1e6-voxel grid.
  const std::size_t step = ed.history().bytes() - before;
  QVERIFY2(step >= 2 * 7 * 7 * 7 && step < 2 * 7 * 7 * 7 + 4096, qPrintable(QString::number(step)));
}

void TestEditorHistory::historyHasAMemoryBound() {
  const ImageGeometry g = grid({40, 40, 40}, {1, 1, 1});
  // Each paint of a 10 mm sphere keeps 2 * 11^3 bytes (about 2.7 kB): a 10 kB budget holds three.
  SegmentEditor ed(std::make_shared<Segmentation>(g, 1), nullptr, 10000);
  const int s = ed.addSegment("s");
  for (int n = 0; n < 6; ++n)
    ed.apply(s, std::make_shared<BrushEffect>(BrushMode::Paint, std::vector<Vec3>{g.indexToPhysical({6.0 + 5 * n, 20, 20})}, 10));
  QVERIFY(ed.history().bytes() <= 10000);
  QVERIFY(ed.history().size() >= 2 && ed.history().size() < 6);
  const std::size_t kept = ed.history().size();
  std::size_t undone = 0;
  while (ed.undo()) ++undone;
  QCOMPARE(undone, kept);
  // The oldest steps are gone: the first spheres stay painted.
  QVERIFY(ed.segmentation().layer(0).bytes()[g.linearIndex(6, 20, 20)] != 0);
  while (ed.redo()) {}
  QVERIFY(ed.history().canUndo());
  // A step larger than the whole budget (a 30 mm sphere: 2 * 31^3 bytes) cannot be undone, nor
  // can anything before it; the edit itself is still made.
  QVERIFY(ed.apply(s, std::make_shared<BrushEffect>(BrushMode::Paint, std::vector<Vec3>{g.indexToPhysical({20, 20, 20})}, 30)));
  QVERIFY(!ed.history().canUndo());
  QCOMPARE(ed.history().bytes(), std::size_t(0));
  QVERIFY(ed.segmentation().layer(0).bytes()[g.linearIndex(20, 20, 34)] != 0);
}

void TestEditorHistory::runnerReportsProgressAndCommits() {
  const ImageGeometry g = grid({64, 64, 64}, {0.5, 0.5, 0.5});
  SegmentEditor ed(std::make_shared<Segmentation>(g, 1), rampImage(g));
  const int s = ed.addSegment("s");
  ed.apply(s, std::make_shared<BrushEffect>(BrushMode::Paint, std::vector<Vec3>{g.indexToPhysical({32, 32, 32})}, 10));
  const Snapshot before = snapshot(ed.segmentation());
  EffectRunner runner;
  std::mutex m;
  std::vector<double> seen;
  std::atomic<bool> finished{false};
  std::thread::id worker;
  QVERIFY(runner.start(ed.prepare(s, std::make_shared<MarginEffect>(2.0)),
                       [&](double f) {
                         std::lock_guard<std::mutex> lock(m);
                         seen.push_back(f);
                         worker = std::this_thread::get_id();
                       },
                       [&] { finished = true; }));
  QVERIFY(!runner.start(ed.prepare(s, std::make_shared<MarginEffect>(1.0))));  // one at a time
  RunOutcome out = runner.take();
  QVERIFY(finished);
  QCOMPARE(out.status, RunOutcome::Status::Done);
  QVERIFY(!seen.empty());
  QVERIFY(worker != std::this_thread::get_id());
  for (std::size_t i = 1; i < seen.size(); ++i) QVERIFY(seen[i] >= seen[i - 1]);
  QVERIFY(seen.back() > 0.99);
  // Nothing changed until the owner commits.
  QVERIFY(snapshot(ed.segmentation()) == before);
  QVERIFY(ed.commit(out.edit, out.result));
  QVERIFY(ed.segmentation().voxelCounts()[s] > before.layers[0].size() / 100);
  QVERIFY(!(snapshot(ed.segmentation()) == before));
  QVERIFY(ed.undo());
  QVERIFY(snapshot(ed.segmentation()) == before);
}

void TestEditorHistory::cancelChangesNothing() {
  const ImageGeometry g = grid({20, 20, 20}, {1, 1, 1});
  SegmentEditor ed(std::make_shared<Segmentation>(g, 1), nullptr);
  const int s = ed.addSegment("s");
  const Snapshot before = snapshot(ed.segmentation());
  const std::size_t steps = ed.history().size();
  std::atomic<int> done{0};
  EffectRunner runner;
  QVERIFY(runner.start(ed.prepare(s, std::make_shared<SlowEffect>(&done))));
  while (done.load() < 5) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  runner.cancel();
  const RunOutcome out = runner.take();
  QCOMPARE(out.status, RunOutcome::Status::Cancelled);
  QVERIFY(done.load() < 200);  // it stopped early
  QCOMPARE(out.result.segment.size(), std::size_t(0));
  QVERIFY(snapshot(ed.segmentation()) == before);
  QCOMPARE(ed.history().size(), steps);
  // The runner is free again and a second run completes.
  done = 0;
  QVERIFY(runner.start(ed.prepare(s, std::make_shared<SlowEffect>(&done))));
  QCOMPARE(runner.take().status, RunOutcome::Status::Done);
  QCOMPARE(done.load(), 200);
}

void TestEditorHistory::cancelAbortsAnItkFilter() {
  const ImageGeometry g = grid({96, 96, 96}, {0.5, 0.5, 0.5});
  SegmentEditor ed(std::make_shared<Segmentation>(g, 1), nullptr);
  const int s = ed.addSegment("s");
  ed.apply(s, std::make_shared<BrushEffect>(BrushMode::Paint, std::vector<Vec3>{g.indexToPhysical({48, 48, 48})}, 20));
  const Snapshot before = snapshot(ed.segmentation());
  EffectRunner runner;
  std::atomic<int> reports{0};
  // Cancel from the first progress report: the distance map is aborted inside ITK.
  QVERIFY(runner.start(ed.prepare(s, std::make_shared<MarginEffect>(5.0)), [&](double) {
    ++reports;
    runner.cancel();
  }));
  QCOMPARE(runner.take().status, RunOutcome::Status::Cancelled);
  QVERIFY(reports.load() >= 1);
  QVERIFY(snapshot(ed.segmentation()) == before);
}

void TestEditorHistory::failureIsReported() {
  const ImageGeometry g = grid({8, 8, 8}, {1, 1, 1});
  SegmentEditor ed(std::make_shared<Segmentation>(g, 1), nullptr);
  const int s = ed.addSegment("s");
  EffectRunner runner;
  QVERIFY(runner.start(ed.prepare(s, std::make_shared<FailingEffect>())));
  const RunOutcome out = runner.take();
  QCOMPARE(out.status, RunOutcome::Status::Failed);
  QVERIFY2(out.error.find("no good") != std::string::npos, out.error.c_str());
  // Refused before running: missing image, missing other segment, wrong grid.
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ed.prepare(s, std::make_shared<ThresholdEffect>(0, 1)));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ed.prepare(s, std::make_shared<LogicalEffect>(LogicalOperation::Add, "x")));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ed.prepare(7, std::make_shared<MarginEffect>(1)));
  QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                           SegmentEditor(std::make_shared<Segmentation>(g, 1), std::make_shared<Volume>(grid({9, 8, 8}, {1, 1, 1}), ScalarType::Int16)));
}

QTEST_APPLESS_MAIN(TestEditorHistory)
#include "test_editor_history.moc"
