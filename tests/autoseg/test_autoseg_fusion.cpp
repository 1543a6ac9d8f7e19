// Label fusion on hand-made votes, the unified segment table across atlases (names, and colours
// where a reader made the name up) and the synthetic intensity table.
#include <QtTest>

#include "AutosegFixtures.h"
#include "autoseg/AutosegTypes.h"
#include "autoseg/LabelFusion.h"
#include "autoseg/LabelTable.h"
#include "autoseg/SyntheticIntensity.h"

using namespace autosegtest;
namespace as = fivrs::autoseg;

class TestAutosegFusion : public QObject {
  Q_OBJECT
 private slots:
  void majorityWinsAndAgreementIsConfidence();
  void tiesGoToTheHeavierAtlas();
  void fusionRefusesMismatchedInput();
  void segmentsMatchByNameAndByColour();
  void tissueTableFollowsNames();
};

namespace {

Volume votes(std::initializer_list<uint8_t> values) {
  ImageGeometry g;
  g.dims = {static_cast<int>(values.size()), 1, 1};
  Volume v(g, ScalarType::UInt8);
  std::copy(values.begin(), values.end(), v.data<uint8_t>());
  return v;
}

std::vector<uint8_t> labelsOf(const Volume& v) { return std::vector<uint8_t>(v.bytes().begin(), v.bytes().end()); }

}  // namespace

void TestAutosegFusion::majorityWinsAndAgreementIsConfidence() {
  const Volume a = votes({1, 1, 2, 0, 2, 1});
  const Volume b = votes({1, 2, 2, 0, 0, 1});
  const Volume c = votes({1, 1, 0, 2, 0, 1});
  const auto f = as::fuseByMajorityVote({&a, &b, &c}, {1, 1, 1}, 2);
  QCOMPARE(labelsOf(f.labels), (std::vector<uint8_t>{1, 1, 2, 0, 0, 1}));
  QCOMPARE(f.voxels, (std::vector<std::size_t>{2, 3, 1}));
  // Label 1: voxels 0 and 5 unanimous, voxel 1 two of three -> (1 + 2/3 + 1) / 3.
  QCOMPARE(f.confidence[1], (1.0 + 2.0 / 3.0 + 1.0) / 3.0);
  QCOMPARE(f.confidence[2], 2.0 / 3.0);
}

void TestAutosegFusion::tiesGoToTheHeavierAtlas() {
  const Volume a = votes({1, 2, 0, 3});
  const Volume b = votes({2, 2, 1, 0});
  auto f = as::fuseByMajorityVote({&a, &b}, {0.9, 0.4}, 3);
  QCOMPARE(labelsOf(f.labels), (std::vector<uint8_t>{1, 2, 0, 3}));
  QCOMPARE(f.confidence[2], 1.0);
  QCOMPARE(f.confidence[1], 0.5);
  f = as::fuseByMajorityVote({&a, &b}, {0.4, 0.9}, 3);
  QCOMPARE(labelsOf(f.labels), (std::vector<uint8_t>{2, 2, 1, 0}));
  QCOMPARE(f.confidence[2], 0.75);
}

void TestAutosegFusion::fusionRefusesMismatchedInput() {
  const Volume a = votes({1, 2});
  const Volume b = votes({1, 2, 3});
  QVERIFY_THROWS_EXCEPTION(as::AutosegError, as::fuseByMajorityVote({&a, &b}, {1, 1}, 3));
  QVERIFY_THROWS_EXCEPTION(as::AutosegError, as::fuseByMajorityVote({&a}, {1, 1}, 3));
  QVERIFY_THROWS_EXCEPTION(as::AutosegError, as::fuseByMajorityVote({}, {}, 3));
}

void TestAutosegFusion::segmentsMatchByNameAndByColour() {
  // Atlas 1 as a FIVRS stack read without labels.json: colour names, its own label values.
  auto first = std::make_shared<Segmentation>(cube(4), 1);
  Segment unnamedBone;
  unnamedBone.name = "Segment_fff9db";
  unnamedBone.color = {1.0, 249 / 255.0, 219 / 255.0};
  unnamedBone.labelValue = 7;
  Segment nerve = anatomySegments()[2];
  nerve.name = "facial_nerve";  // case differs
  nerve.labelValue = 9;
  first->segments() = {unnamedBone, nerve};
  first->layer(0).data<uint8_t>()[0] = 7;
  first->layer(0).data<uint8_t>()[1] = 9;
  auto second = anatomy(cube(4));
  second->layer(0).data<uint8_t>()[0] = kBone;

  as::LabelTable table;
  table.add("first", *first);
  table.add("second", *second);
  // Bone matched by colour (and named by the second atlas), the nerve by name, three new ones.
  QCOMPARE(table.segments().size(), std::size_t(5));
  QCOMPARE(table.segments()[0].name, std::string("Bone"));
  QCOMPARE(table.segments()[1].name, std::string("facial_nerve"));
  const Volume u = table.unifiedLabels(0, "first", *first);
  QCOMPARE(int(u.data<uint8_t>()[0]), 1);
  QCOMPARE(int(u.data<uint8_t>()[1]), 2);
  QCOMPARE(int(table.unifiedLabels(1, "second", *second).data<uint8_t>()[0]), 1);
  QVERIFY(as::LabelTable::isColourName("Segment_fff9db"));
  QVERIFY(!as::LabelTable::isColourName("Segment_1"));
}

void TestAutosegFusion::tissueTableFollowsNames() {
  using T = as::ImagingTissue;
  QCOMPARE(as::imagingTissueForName("Empty/air"), T::Air);
  QCOMPARE(as::imagingTissueForName("EAC"), T::Air);
  QCOMPARE(as::imagingTissueForName("Bone"), T::Bone);
  QCOMPARE(as::imagingTissueForName("Malleus"), T::Bone);
  QCOMPARE(as::imagingTissueForName("Bony_Labyrinth"), T::Fluid);
  QCOMPARE(as::imagingTissueForName("Vestibular_Aqueduct"), T::Fluid);
  QCOMPARE(as::imagingTissueForName("IAC"), T::Fluid);
  QCOMPARE(as::imagingTissueForName("Superior_Vestibular_Nerve"), T::SoftTissue);
  QCOMPARE(as::imagingTissueForName("Chorda_Tympani"), T::SoftTissue);
  QCOMPARE(as::imagingTissueForName("Sinus_+_Dura"), T::Vessel);
  QCOMPARE(as::imagingTissueForName("ICA"), T::Vessel);
  QCOMPARE(as::imagingTissueForName("TMJ"), T::SoftTissue);
  QCOMPARE(as::hounsfield(T::Bone), 1500.0);
  QCOMPARE(as::hounsfield(T::Air), -1000.0);
  const Volume v = as::synthesizeIntensity(*anatomy(cube(48)));
  const ImageGeometry& g = v.geometry();
  QCOMPARE(v.valueAt(static_cast<int>(g.dims[0] / 2), 24, 24), 1500.0);  // inside the bone
  QCOMPARE(v.valueAt(30, 20, 27), 10.0);                                 // the labyrinth
  QCOMPARE(v.valueAt(0, 0, 0), -1000.0);                                 // outside
}

QTEST_GUILESS_MAIN(TestAutosegFusion)
#include "test_autoseg_fusion.moc"
