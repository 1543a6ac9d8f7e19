// The Segments panel's material column on screen (Xvfb): the cell's editor lists the six
// materials and picking one reaches the Document (hardness and critical flag with it).
#include <QComboBox>
#include <QTableView>
#include <QtTest>

#include "model/Document.h"
#include "model/SegmentTableModel.h"
#include "support/GuiTestMain.h"
#include "support/SyntheticDataset.h"
#include "widgets/SegmentsPanel.h"

using namespace fivrs;

class TestSegmentsPanel : public QObject {
  Q_OBJECT
 private slots:
  void materialIsPickedFromAList() {
    Document doc;
    doc.addDataset(test::makeBoxesDataset());
    SegmentsPanel panel(&doc);
    panel.resize(900, 300);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    const QModelIndex bone = panel.model()->index(0, SegmentTableModel::Material);
    QCOMPARE(bone.data().toString(), QString("Bone"));
    panel.table()->edit(bone);
    auto* combo = panel.table()->findChild<QComboBox*>("material-editor");
    QVERIFY(combo);
    QCOMPARE(combo->count(), 6);
    QCOMPARE(combo->currentData().toString(), QString("bone"));
    QCOMPARE(combo->itemText(combo->findData("otic_capsule")), QString("Otic capsule"));
    combo->setCurrentIndex(combo->findData("vessel"));
    // Committing the editor (what leaving the cell does) writes it through the model.
    QMetaObject::invokeMethod(panel.table(), "commitData", Q_ARG(QWidget*, combo));
    QVERIFY(doc.segment(0)->material == TissueMaterial::Vessel);
    QVERIFY(doc.segment(0)->critical);
    QCOMPARE(doc.segment(0)->hardness, defaultHardness(TissueMaterial::Vessel));
    QCOMPARE(bone.data().toString(), QString("Vessel"));
  }
};

FIVRS_GUI_TEST_MAIN(TestSegmentsPanel)
#include "test_segments_panel.moc"
