// Document and its table models, headless: edits emit one signal and every model sees them.
#include <QSignalSpy>
#include <QtTest>

#include "model/DatasetTableModel.h"
#include "model/Document.h"
#include "model/SegmentTableModel.h"
#include "support/SyntheticDataset.h"

using namespace fivrs;

class TestDocument : public QObject {
  Q_OBJECT
 private slots:
  void addActivatesAndCentresCrosshair() {
    Document doc;
    QSignalSpy added(&doc, &Document::datasetsChanged);
    QSignalSpy active(&doc, &Document::activeDatasetChanged);
    auto d = test::makeBoxesDataset();
    QCOMPARE(doc.addDataset(d), 0);
    QCOMPARE(added.count(), 1);
    QCOMPARE(active.count(), 1);
    QCOMPARE(doc.activeDataset(), d);
    const Vec3 c = doc.crosshair.get();
    // Centre of a 20x16x12 grid at (1,1,2) mm from (-10,-8,-12): (-0.5, -0.5, -1).
    QCOMPARE(c[0], -0.5);
    QCOMPARE(c[1], -0.5);
    QCOMPARE(c[2], -1.0);
    QCOMPARE(doc.sliceDisplay.windowLevel.get(), kCtWindowPresets[1].value);
  }

  void voxelCountsAreCountedOnce() {
    Document doc;
    doc.addDataset(test::makeBoxesDataset());
    const auto& counts = doc.segmentVoxelCounts(0);
    QCOMPARE(counts.size(), std::size_t(2));
    QCOMPARE(counts[0], std::size_t(6 * 6 * 6));
    QCOMPARE(counts[1], std::size_t(4 * 4 * 2));
  }

  void segmentEditsEmitOnceAndOnlyOnChange() {
    Document doc;
    doc.addDataset(test::makeBoxesDataset());
    QSignalSpy changed(&doc, &Document::segmentChanged);
    doc.setSegmentVisible2D(0, false);
    doc.setSegmentVisible2D(0, false);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(changed.at(0).at(0).toInt(), 0);
    QVERIFY(!doc.segment(0)->visible2D);
    doc.setSegmentOpacity(1, 7.0);  // clamped
    QCOMPARE(doc.segment(1)->opacity, 1.0);
    QCOMPARE(changed.count(), 1);   // 1.0 was already the value
    doc.setSegmentOpacity(1, 0.25);
    doc.setSegmentName(1, "");      // refused: a segment needs a name
    doc.setSegmentName(1, "Facial_Nerve");
    doc.setSegmentCritical(0, true);
    doc.setSegmentColor(0, {0, 0, 1});
    doc.setSegmentVisible3D(0, false);
    QCOMPARE(changed.count(), 6);
    QCOMPARE(doc.segment(1)->name, std::string("Facial_Nerve"));
    QVERIFY(doc.segment(0)->critical);
    QVERIFY(!doc.segment(0)->visible3D);
    doc.setSegmentVisible2D(5, true);  // no such segment: ignored, no crash
    QCOMPARE(changed.count(), 6);
  }

  void closeMovesActiveAndEmptiesCleanly() {
    Document doc;
    doc.addDataset(test::makeBoxesDataset());
    doc.addDataset(test::makeBoxesDataset({8, 8, 8}));
    QCOMPARE(doc.activeIndex(), 1);
    QSignalSpy active(&doc, &Document::activeDatasetChanged);
    doc.closeDataset(1);
    QCOMPARE(doc.activeIndex(), 0);
    QCOMPARE(active.count(), 1);
    doc.closeDataset(0);
    QCOMPARE(doc.activeIndex(), -1);
    QCOMPARE(doc.segmentCount(), 0);
    QVERIFY(doc.segment(0) == nullptr);
  }

  void segmentTableShowsAndEditsThroughDocument() {
    Document doc;
    SegmentTableModel model(&doc);
    QCOMPARE(model.rowCount(), 0);
    doc.addDataset(test::makeBoxesDataset());
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.data(model.index(1, SegmentTableModel::Name), Qt::DisplayRole).toString(), QString("Facial nerve"));
    QCOMPARE(model.data(model.index(1, SegmentTableModel::Label), Qt::DisplayRole).toInt(), 2);
    QCOMPARE(model.data(model.index(0, SegmentTableModel::Voxels), Qt::DisplayRole).toULongLong(), 216ull);
    QCOMPARE(model.data(model.index(1, SegmentTableModel::Critical), Qt::CheckStateRole).toInt(), int(Qt::Checked));
    QCOMPARE(model.data(model.index(0, SegmentTableModel::Color), Qt::DecorationRole).value<QColor>(), QColor(255, 0, 0));

    QSignalSpy dataChanged(&model, &QAbstractItemModel::dataChanged);
    QVERIFY(model.setData(model.index(0, SegmentTableModel::Visible3D), Qt::Unchecked, Qt::CheckStateRole));
    QVERIFY(!doc.segment(0)->visible3D);
    QCOMPARE(dataChanged.count(), 1);
    QVERIFY(model.setData(model.index(0, SegmentTableModel::Opacity), 0.5, Qt::EditRole));
    QCOMPARE(doc.segment(0)->opacity, 0.5);
    QVERIFY(!model.setData(model.index(0, SegmentTableModel::Name), "   ", Qt::EditRole));
    QVERIFY(model.setData(model.index(0, SegmentTableModel::Color), QColor(0, 255, 0), Qt::EditRole));
    QCOMPARE(doc.segment(0)->color, (Color{0, 1, 0}));
    QVERIFY(model.flags(model.index(0, SegmentTableModel::Critical)) & Qt::ItemIsUserCheckable);
    QVERIFY(!(model.flags(model.index(0, SegmentTableModel::Voxels)) & Qt::ItemIsEditable));
  }

  // The material column: shows the material, is edited with the file word, and the hardness and
  // critical flag follow the new material; a word that names no material is refused.
  void segmentTableMaterialColumn() {
    Document doc;
    SegmentTableModel model(&doc);
    doc.addDataset(test::makeBoxesDataset());
    const QModelIndex nerve = model.index(1, SegmentTableModel::Material);
    QCOMPARE(model.data(nerve, Qt::DisplayRole).toString(), QString("Nerve"));
    QCOMPARE(model.data(nerve, Qt::EditRole).toString(), QString("nerve"));
    QVERIFY(model.data(nerve, Qt::ToolTipRole).toString().contains("0.35"));
    QVERIFY(model.flags(nerve) & Qt::ItemIsEditable);
    QCOMPARE(model.headerData(SegmentTableModel::Material, Qt::Horizontal, Qt::DisplayRole).toString(), QString("Material"));
    QCOMPARE(SegmentTableModel::materialKeys(),
             (QStringList{"bone", "otic_capsule", "soft_tissue", "nerve", "vessel", "air"}));

    QSignalSpy changed(&doc, &Document::segmentChanged);
    QVERIFY(model.setData(nerve, "otic_capsule", Qt::EditRole));
    QVERIFY(doc.segment(1)->material == TissueMaterial::OticCapsule);
    QCOMPARE(doc.segment(1)->hardness, defaultHardness(TissueMaterial::OticCapsule));
    QCOMPARE(model.data(nerve, Qt::DisplayRole).toString(), QString("Otic capsule"));
    QVERIFY(model.setData(model.index(0, SegmentTableModel::Material), "vessel", Qt::EditRole));
    QVERIFY(doc.segment(0)->critical);  // vessels are critical
    QCOMPARE(model.data(model.index(0, SegmentTableModel::Critical), Qt::CheckStateRole).toInt(), int(Qt::Checked));
    QCOMPARE(changed.count(), 2);
    QVERIFY(!model.setData(nerve, "granite", Qt::EditRole));
    QVERIFY(model.setData(nerve, "otic_capsule", Qt::EditRole));  // unchanged: no signal
    QCOMPARE(changed.count(), 2);
  }

  void datasetTableListsGeometry() {
    Document doc;
    DatasetTableModel model(&doc);
    doc.addDataset(test::makeBoxesDataset());
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.data(model.index(0, DatasetTableModel::Dims), Qt::DisplayRole).toString(), QString("20 x 16 x 12"));
    QCOMPARE(model.data(model.index(0, DatasetTableModel::Spacing), Qt::DisplayRole).toString(), QString("1 x 1 x 2 mm"));
    QCOMPARE(model.data(model.index(0, DatasetTableModel::Type), Qt::DisplayRole).toString(), QString("int16"));
    doc.closeDataset(0);
    QCOMPARE(model.rowCount(), 0);
  }

  void propertyObserversSeeChanges() {
    Property<int> p{1};
    int seen = 0, calls = 0;
    Subscription s = p.observe([&](const int& v) { seen = v; ++calls; });
    QVERIFY(s.active());
    p.set(1);
    QCOMPARE(calls, 0);
    p.set(3);
    QCOMPARE(seen, 3);
    s.reset();
    QVERIFY(!s.active());
    p.set(4);
    QCOMPARE(calls, 1);
    QCOMPARE(p.observerCount(), std::size_t(0));
  }

  // A subscription ends its observer when it goes (moved, reassigned or destroyed); one that
  // outlives its property is harmless; an observer removed by another during set() is not called.
  void subscriptionsUnsubscribeOnDestruction() {
    Property<int> p{0};
    int a = 0, b = 0;
    {
      Subscription first = p.observe([&](const int&) { ++a; });
      Subscription moved = std::move(first);
      QVERIFY(!first.active());
      QVERIFY(moved.active());
      p.set(1);
      QCOMPARE(a, 1);
    }
    p.set(2);
    QCOMPARE(a, 1);
    QCOMPARE(p.observerCount(), std::size_t(0));

    Subscription second;
    Subscription killer = p.observe([&](const int&) { second.reset(); });
    second = p.observe([&](const int&) { ++b; });
    p.set(3);
    QCOMPARE(b, 0);  // removed by the first observer before its turn
    second = p.observe([&](const int&) { ++b; });
    second = p.observe([&](const int&) { b += 10; });  // reassigning drops the old observer
    killer.reset();
    p.set(4);
    QCOMPARE(b, 10);

    Subscription outlives;
    {
      Property<double> gone{1.0};
      outlives = gone.observe([](const double&) {});
      QVERIFY(outlives.active());
    }
    QVERIFY(!outlives.active());
    outlives.reset();  // nothing to remove, nothing touched
  }

  // Drilling and replay carve through the Document: the views hear of the box, and only when
  // the carved data set is the one shown.
  void occupancyEditsGoThroughTheDocument() {
    Document doc;
    auto shown = test::makeBoxesDataset();
    auto other = test::makeBoxesDataset();
    doc.addDataset(other);
    doc.addDataset(shown);  // active
    std::vector<VoxelBox> changed;
    connect(&doc, &Document::voxelsChanged, this, [&](const VoxelBox& b) { changed.push_back(b); });
    doc.setOccupancy(shown, std::make_shared<Volume>(shown->geometry(), ScalarType::UInt8));
    QVERIFY(shown->occupancy);
    QCOMPARE(changed.size(), std::size_t(1));
    QCOMPARE(changed[0].hi, shown->geometry().wholeBox().hi);
    VoxelBox box;
    box.lo = {1, 2, 3};
    box.hi = {4, 5, 6};
    doc.editOccupancy(shown, [&](Volume& occupancy) {
      occupancy.data<uint8_t>()[0] = 7;
      return box;
    });
    QCOMPARE(int(shown->occupancy->data<uint8_t>()[0]), 7);
    QCOMPARE(changed.size(), std::size_t(2));
    QCOMPARE(changed[1].lo, box.lo);
    doc.setOccupancy(other, std::make_shared<Volume>(other->geometry(), ScalarType::UInt8));
    doc.editOccupancy(other, [&](Volume&) { return box; });
    QCOMPARE(changed.size(), std::size_t(2));  // not shown: nothing to redraw
    // A new segmentation with its warnings (a resampled one says so).
    QSignalSpy replaced(&doc, &Document::segmentationReplaced);
    doc.setSegmentation(1, shown->segmentation, {{"resampled", "segmentation resampled onto the scan"}});
    QCOMPARE(replaced.count(), 1);
    QCOMPARE(QString::fromStdString(shown->warnings.back().code), QString("resampled"));
  }

  void criticalDefaults() {
    QVERIFY(isCriticalByDefault("Facial_Nerve"));
    QVERIFY(isCriticalByDefault("Sinus_+_Dura"));
    QVERIFY(isCriticalByDefault("ICA"));
    QVERIFY(isCriticalByDefault("Bony_Labyrinth"));
    QVERIFY(isCriticalByDefault("Cochlea"));
    QVERIFY(isCriticalByDefault("Semicircular canals"));
    QVERIFY(!isCriticalByDefault("Bone"));
    QVERIFY(!isCriticalByDefault("EAC"));
    QVERIFY(!isCriticalByDefault("Vertical ridge"));  // "ica" inside a word is not the ICA
    QVERIFY(!isCriticalByDefault("Malleus"));
  }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "test_document.moc"
