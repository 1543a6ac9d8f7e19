// StrokeHistory: the undo log in one preallocated ring. A stroke gives back each voxel's first
// "before" once; the oldest strokes make room when the ring is full; a stroke that alone outgrows
// the ring is not undoable; at most maxStrokes strokes are kept.
#include <QtTest>

#include <map>
#include <vector>

#include "sim/StrokeHistory.h"

using fivrs::sim::StrokeHistory;

namespace {
// The newest stroke's entries, as popStroke() gives them (newest first).
std::vector<std::pair<std::size_t, int>> pop(StrokeHistory& h, bool* had = nullptr) {
  std::vector<std::pair<std::size_t, int>> out;
  const bool any = h.popStroke([&](std::size_t v, uint8_t before) { out.push_back({v, before}); });
  if (had) *had = any;
  return out;
}
using Entries = std::vector<std::pair<std::size_t, int>>;
}  // namespace

class TestStrokeHistory : public QObject {
  Q_OBJECT
 private slots:
  void eachVoxelOncePerStroke() {
    StrokeHistory h(1000, 4, 100);
    h.recordChange(5, 200);  // no stroke open: not logged
    h.beginStroke();
    h.recordChange(5, 255);
    h.recordChange(6, 128);
    h.recordChange(5, 100);  // already logged: the first "before" is what undo restores
    h.endStroke();
    QCOMPARE(h.strokeCount(), std::size_t(1));
    h.beginStroke();
    h.recordChange(5, 100);  // a new stroke logs it again
    h.endStroke();
    QCOMPARE(pop(h), (Entries{{5, 100}}));
    QCOMPARE(pop(h), (Entries{{6, 128}, {5, 255}}));
    bool had = true;
    QVERIFY(pop(h, &had).empty());
    QVERIFY(!had);
  }

  void emptyStrokesAreNotKept() {
    StrokeHistory h(10, 4, 10);
    h.beginStroke();
    h.endStroke();
    QCOMPARE(h.strokeCount(), std::size_t(0));
    h.beginStroke();
    h.recordChange(1, 9);
    QCOMPARE(pop(h), (Entries{{1, 9}}));  // popping closes the open stroke first
    QVERIFY(!h.inStroke());
  }

  void oldestStrokesMakeRoom() {
    StrokeHistory h(1000, 10, 8);
    for (int s = 0; s < 3; ++s) {  // three strokes of three entries: 9 > 8
      h.beginStroke();
      for (int k = 0; k < 3; ++k) h.recordChange(std::size_t(10 * s + k), uint8_t(s));
      h.endStroke();
    }
    QCOMPARE(h.strokeCount(), std::size_t(2));
    QCOMPARE(pop(h), (Entries{{22, 2}, {21, 2}, {20, 2}}));
    QCOMPARE(pop(h), (Entries{{12, 1}, {11, 1}, {10, 1}}));
    QCOMPARE(h.strokeCount(), std::size_t(0));
    // The ring wraps: entries written after the pops land in reused slots and read back right.
    for (int s = 0; s < 5; ++s) {
      h.beginStroke();
      h.recordChange(std::size_t(100 + s), uint8_t(50 + s));
      h.recordChange(std::size_t(200 + s), uint8_t(60 + s));
      h.endStroke();
    }
    QCOMPARE(h.strokeCount(), std::size_t(4));
    QCOMPARE(pop(h), (Entries{{204, 64}, {104, 54}}));
    QCOMPARE(pop(h), (Entries{{203, 63}, {103, 53}}));
  }

  void aStrokeLargerThanTheRingIsNotUndoable() {
    StrokeHistory h(1000, 4, 4);
    h.beginStroke();
    h.recordChange(1, 1);
    h.endStroke();
    h.beginStroke();
    for (std::size_t v = 10; v < 20; ++v) h.recordChange(v, 7);
    h.endStroke();
    QCOMPARE(h.overflowedStrokes(), std::size_t(1));
    QCOMPARE(h.strokeCount(), std::size_t(0));  // the big one is forgotten, and so is the one before it
    // Its marks were cleared: the next stroke logs those voxels.
    h.beginStroke();
    h.recordChange(10, 3);
    h.endStroke();
    QCOMPARE(pop(h), (Entries{{10, 3}}));
  }

  void atMostMaxStrokes() {
    StrokeHistory h(1000, 3, 1000);
    for (int s = 0; s < 6; ++s) {
      h.beginStroke();
      h.recordChange(std::size_t(s), uint8_t(s));
      h.endStroke();
    }
    QCOMPARE(h.strokeCount(), std::size_t(3));
    QCOMPARE(pop(h), (Entries{{5, 5}}));
    QCOMPARE(pop(h), (Entries{{4, 4}}));
    QCOMPARE(pop(h), (Entries{{3, 3}}));
    QCOMPARE(h.strokeCount(), std::size_t(0));
  }

  void clearForgetsEverything() {
    StrokeHistory h(100, 3, 100);
    h.beginStroke();
    h.recordChange(1, 1);
    h.endStroke();
    h.beginStroke();
    h.recordChange(2, 2);
    h.clear();
    QCOMPARE(h.strokeCount(), std::size_t(0));
    QVERIFY(!h.inStroke());
    h.beginStroke();
    h.recordChange(2, 9);  // its mark went with clear()
    QCOMPARE(pop(h), (Entries{{2, 9}}));
    QCOMPARE(h.entryCapacity(), std::size_t(100));
    QCOMPARE(StrokeHistory(10, 3, 1 << 20).entryCapacity(), std::size_t(10));  // never more than the voxels
  }
};

QTEST_GUILESS_MAIN(TestStrokeHistory)
#include "test_stroke_history.moc"
