// Tissue materials: the six materials and their defaults, the whole-word name rules, and the
// built-in FIVRS anatomy colour table against the labels.json the FIVRS data ships with.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include "core/FivrsAnatomyTable.h"
#include "core/Segment.h"
#include "core/TissueNameRules.h"

using namespace fivrs;

namespace {
const char* key(const std::string& name) { return tissueMaterialKey(defaultTissueMaterial(name)); }
}  // namespace

class TestTissueMaterials : public QObject {
  Q_OBJECT
 private slots:
  void keysRoundTripAndUnknownWordsAreRefused() {
    for (TissueMaterial m : kAllTissueMaterials) {
      QVERIFY(tissueMaterialFromKey(tissueMaterialKey(m)) == m);
      QVERIFY(tissueMaterialFromKey(tissueMaterialLabel(m)) == m);  // "Otic capsule"
    }
    QVERIFY(tissueMaterialFromKey(" OTIC-CAPSULE ") == TissueMaterial::OticCapsule);
    QVERIFY(!tissueMaterialFromKey("granite"));
    QVERIFY(!tissueMaterialFromKey(""));
  }

  void defaultsOrderTheMaterialsAsTheDrillFeelsThem() {
    QVERIFY(defaultHardness(TissueMaterial::OticCapsule) > defaultHardness(TissueMaterial::Bone));
    for (TissueMaterial soft : {TissueMaterial::SoftTissue, TissueMaterial::Nerve, TissueMaterial::Vessel})
      QVERIFY(defaultHardness(soft) < defaultHardness(TissueMaterial::Bone));
    QVERIFY(defaultHardness(TissueMaterial::Air) > 0.0);
    QVERIFY(defaultHardness(TissueMaterial::Air) < defaultHardness(TissueMaterial::SoftTissue));
    QVERIFY(isCriticalByDefault(TissueMaterial::Nerve) && isCriticalByDefault(TissueMaterial::Vessel) &&
            isCriticalByDefault(TissueMaterial::OticCapsule));
    QVERIFY(!isCriticalByDefault(TissueMaterial::Bone) && !isCriticalByDefault(TissueMaterial::SoftTissue) &&
            !isCriticalByDefault(TissueMaterial::Air));
  }

  void wordsSplitAtEveryNonLetter() {
    QCOMPARE(nameWords("Sinus_+_Dura"), (std::vector<std::string>{"sinus", "dura"}));
    QCOMPARE(nameWords("Segment12-left ICA (2)"), (std::vector<std::string>{"segment", "left", "ica"}));
    QCOMPARE(nameWords("Empty/air"), (std::vector<std::string>{"empty", "air"}));
    QVERIFY(nameWords("_ 1+-").empty());
  }

  // The cases the substring guess got wrong, and the ones whole words must not break.
  void wholeWordRules_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("material");
    const std::vector<std::pair<const char*, const char*>> cases{
        {"Cochlear_Nerve", "nerve"},  // "cochlea" inside it made it otic capsule
        {"Superior_Vestibular_Nerve", "nerve"},
        {"Inferior vestibular nerve", "nerve"},
        {"Facial nerve canal", "nerve"},  // a nerve is never bone
        {"CN VII", "nerve"},
        {"Cortical bone", "bone"},        // "ica" inside "cortical" is not the ICA
        {"Vertical ridge", "bone"},
        {"cervical vertebral column", "bone"},
        {"Left ICA", "vessel"},
        {"Internal carotid artery", "vessel"},
        {"Sigmoid sinus", "vessel"},
        {"Dura_Tegmen", "vessel"},
        {"Sinus tympani", "air"},  // a recess of the middle ear, no venous sinus
        {"Sphenoid sinus", "air"},
        {"Mastoid air cells", "air"},  // air, not mastoid bone
        {"Mastoid", "bone"},
        {"External auditory canal", "air"},
        {"Internal auditory canal", "nerve"},  // its contents: the VIIth and VIIIth nerves
        {"Middle ear", "air"},
        {"right lung", "air"},
        {"Semicircular canals", "otic_capsule"},
        {"LSCC", "otic_capsule"},
        {"Vestibule", "otic_capsule"},
        {"Dense bone (otic capsule)", "otic_capsule"},
        {"Tegmen tympani", "bone"},
        {"Stapes", "bone"},
        {"ossicles", "bone"},
        {"Tensor tympani", "soft_tissue"},
        {"Tympanic membrane", "soft_tissue"},
        {"Brain", "soft_tissue"},
        {"tissue", "soft_tissue"},
        {"Segment_1", "bone"},
    };
    for (const auto& [name, material] : cases) QTest::newRow(name) << QString(name) << QString(material);
  }
  void wholeWordRules() {
    QFETCH(QString, name);
    QFETCH(QString, material);
    QCOMPARE(QString(key(name.toStdString())), material);
  }

  void criticalFollowsTheMaterialAndTheTegmen() {
    QVERIFY(isCriticalByDefault("Cochlear_Nerve"));
    QVERIFY(isCriticalByDefault("Sinus_+_Dura"));
    QVERIFY(isCriticalByDefault("Bony_Labyrinth"));
    QVERIFY(isCriticalByDefault("Tegmen tympani"));  // bone, but it guards the dura
    QVERIFY(!isCriticalByDefault("Bone"));
    QVERIFY(!isCriticalByDefault("EAC"));
    QVERIFY(!isCriticalByDefault("Cortical bone"));
    QVERIFY(!isCriticalByDefault("Malleus"));
  }

  void applyAndSetKeepHardnessAndCriticalWithTheMaterial() {
    Segment s;
    s.name = "Cochlear_Nerve";
    applyTissueDefaults(s);
    QVERIFY(s.material == TissueMaterial::Nerve);
    QCOMPARE(s.hardness, defaultHardness(TissueMaterial::Nerve));
    QVERIFY(s.critical);
    setTissueMaterial(s, TissueMaterial::Bone);
    QCOMPARE(s.hardness, 1.0);
    QVERIFY(!s.critical);
    Segment plain;  // a default segment is consistent bone
    QVERIFY(plain.material == TissueMaterial::Bone);
    QCOMPARE(plain.hardness, defaultHardness(TissueMaterial::Bone));
  }

  // The built-in table is the FIVRS colour table: the same names and colours, in the same order,
  // as the labels.json the FIVRS data ships with, and its materials are what the rules say.
  void builtInTableIsTheFivrsTable() {
    QFile f(QString(FIVRS_SHARED_DATA_DIR) + "/fivrs-ear3-171/labels.json");
    QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(f.fileName()));
    const QJsonArray labels = QJsonDocument::fromJson(f.readAll()).object().value("labels").toArray();
    const auto& table = fivrsAnatomyTable();
    QCOMPARE(std::size_t(labels.size()), table.size());
    for (int i = 0; i < labels.size(); ++i) {
      const QJsonObject o = labels[i].toObject();
      const FivrsAnatomyEntry& e = table[std::size_t(i)];
      QCOMPARE(o.value("name").toString(), QString(e.name));
      const QJsonArray rgba = o.value("rgba").toArray();
      for (int k = 0; k < 4; ++k) QCOMPARE(rgba[k].toInt(), int(e.rgba[std::size_t(k)]));
      QVERIFY2(findFivrsAnatomyByName(e.name) == &e, e.name);
      QVERIFY2(defaultTissueMaterial(e.name) == e.material, e.name);
      // The rules alone agree with the table, so a renamed copy ("Facial nerve") is treated alike.
      QVERIFY2(tissueMaterialFromNameRules(e.name) == std::optional<TissueMaterial>(e.material), e.name);
    }
    QVERIFY(findFivrsAnatomyByName("facial nerve") == findFivrsAnatomyByName("Facial_Nerve"));
    QVERIFY(!findFivrsAnatomyByName("Facial"));
  }
};

QTEST_APPLESS_MAIN(TestTissueMaterials)
#include "test_tissue_materials.moc"
