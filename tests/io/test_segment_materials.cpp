// Every segment name in ../shared/data, loaded through the readers the workstation uses: each
// gets the material decided for it below (a name found there without a decision fails the test,
// so new data gets one), nerves are never bone, and FIVRS's anatomies without a labels.json get
// the FIVRS table's names, with their PNG artefact colours merged and nothing tiny left over.
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include <map>
#include <set>

#include "core/TissueNameRules.h"
#include "io/DataSource.h"

using namespace fivrs;

namespace {
const QString kData = FIVRS_SHARED_DATA_DIR;

// The material of every name the shared data holds. EAC: the canal's air (its bony wall is
// "Bone"); IAC: the nerves in the canal; lungs: air; Slicer's "tissue": soft tissue.
const std::map<std::string, const char*> kDecided{
    {"Empty/air", "air"},
    {"Bone", "bone"},
    {"Sinus_+_Dura", "vessel"},
    {"EAC", "air"},
    {"TMJ", "soft_tissue"},
    {"ICA", "vessel"},
    {"IAC", "nerve"},
    {"Bony_Labyrinth", "otic_capsule"},
    {"Facial_Nerve", "nerve"},
    {"Incus", "bone"},
    {"Chorda_Tympani", "nerve"},
    {"Malleus", "bone"},
    {"Cochlear_Nerve", "nerve"},
    {"Vestibular_Aqueduct", "otic_capsule"},
    {"Stapes", "bone"},
    {"Superior_Vestibular_Nerve", "nerve"},
    {"Inferior_Vestibular_Nerve", "nerve"},
    {"ribs", "bone"},
    {"cervical vertebral column", "bone"},
    {"thoracic vertebral column", "bone"},
    {"lumbar vertebral column", "bone"},
    {"right lung", "air"},
    {"left lung", "air"},
    {"tissue", "soft_tissue"},
};

bool soundsLikeNerve(const std::string& name) {
  for (const std::string& w : nameWords(name))
    if (w == "nerve" || w == "nerves" || w == "chorda") return true;
  return false;
}

const Segment* named(const Dataset& d, const std::string& name) {
  for (const Segment& s : d.segmentation->segments())
    if (s.name == name) return &s;
  return nullptr;
}

std::size_t voxelsOf(const Dataset& d, const std::string& name) {
  const auto counts = d.segmentation->voxelCounts();
  for (std::size_t s = 0; s < counts.size(); ++s)
    if (d.segmentation->segments()[s].name == name) return counts[s];
  return 0;
}

const Warning* warning(const Dataset& d, const std::string& code) {
  for (const Warning& w : d.warnings)
    if (w.code == code) return &w;
  return nullptr;
}

std::shared_ptr<Dataset> load(const QString& path) {
  const LoadResult r = loadDataSource(path.toStdString());
  if (!r.ok() || r.datasets.empty() || !r.datasets[0]->segmentation) return nullptr;
  return r.datasets[0];
}
}  // namespace

class TestSegmentMaterials : public QObject {
  Q_OBJECT
 private slots:
  void everyNameInTheSharedDataGetsItsMaterial() {
    std::set<std::string> names;
    int files = 0;
    QDirIterator it(kData, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
      const QString path = it.next();
      if (it.fileName() == "labels.json") {
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        for (const auto& l : QJsonDocument::fromJson(f.readAll()).object().value("labels").toArray())
          names.insert(l.toObject().value("name").toString().toStdString());
        ++files;
        continue;
      }
      const bool seg = path.endsWith(".seg.nrrd"), adf = path.endsWith(".yaml") && path.contains("/ADF/");
      if (!seg && !adf) continue;
      const auto d = load(path);
      QVERIFY2(d, qPrintable(path));
      ++files;
      for (const Segment& s : d->segmentation->segments()) {
        names.insert(s.name);
        const auto decided = kDecided.find(s.name);
        QVERIFY2(decided != kDecided.end(), qPrintable(path + ": no material decided for '" + QString::fromStdString(s.name) + "'"));
        QVERIFY2(std::string(tissueMaterialKey(s.material)) == decided->second,
                 qPrintable(path + ": " + QString::fromStdString(s.name) + " loads as " + tissueMaterialKey(s.material)));
        QCOMPARE(s.hardness, defaultHardness(s.material));
        QCOMPARE(s.critical, isCriticalByDefault(s.name));
        if (soundsLikeNerve(s.name)) QVERIFY2(s.material == TissueMaterial::Nerve, s.name.c_str());
      }
    }
    QVERIFY2(files >= 5, "expected the three ADF volumes, their labels.json and Slicer's seg.nrrd");
    for (const std::string& n : names) {
      const auto decided = kDecided.find(n);
      QVERIFY2(decided != kDecided.end(), ("no material decided for '" + n + "'").c_str());
      QCOMPARE(std::string(key(n)), std::string(decided->second));
      QVERIFY2(!soundsLikeNerve(n) || defaultTissueMaterial(n) == TissueMaterial::Nerve, n.c_str());
    }
  }

  // ear3 carries its labels.json: the eight alpha-254 artefacts it lists all join their structure.
  void ear3ArtefactsAllJoinTheirStructure() {
    const auto d = load(kData + "/fivrs-ear3-171/ADF/volume_171.yaml");
    QVERIFY(d);
    QCOMPARE(d->segmentation->segments().size(), std::size_t(16));
    QVERIFY(!warning(*d, "unknown-colors"));
    QVERIFY(warning(*d, "merged-colors"));
    QVERIFY(named(*d, "Bone")->hardness > named(*d, "Cochlear_Nerve")->hardness);
    QVERIFY(named(*d, "Bony_Labyrinth")->hardness > named(*d, "Bone")->hardness);
  }

  // RT138 and LT143 have no labels.json: names from the built-in table; the artefact colours
  // (wrapped ones too) join their structure; what no entry explains is background, with a warning.
  void fivrsAnatomiesWithoutLabelsGetTheTablesNames() {
    const auto rt = load(kData + "/fivrs-anatomies/ADF/volume_256_RT138.yaml");
    QVERIFY(rt);
    QCOMPARE(rt->segmentation->segments().size(), std::size_t(16));
    QVERIFY(warning(*rt, "builtin-color-table"));
    QVERIFY(!warning(*rt, "unknown-colors"));
    QCOMPARE(voxelsOf(*rt, "Stapes"), std::size_t(242 + 20));  // its one artefact colour, 62 249 218 254
    QCOMPARE(voxelsOf(*rt, "Bone"), std::size_t(1960274));
    QCOMPARE(named(*rt, "Bone")->labelValue, 1);  // FIVRS label values, as ear3's
    QVERIFY(named(*rt, "Facial_Nerve")->critical);

    const auto lt = load(kData + "/fivrs-anatomies/ADF/volume_256_LT143.yaml");
    QVERIFY(lt);
    QCOMPARE(lt->segmentation->segments().size(), std::size_t(16));
    QCOMPARE(voxelsOf(*lt, "Sinus_+_Dura"), std::size_t(1759033 + 2085));
    QCOMPARE(voxelsOf(*lt, "Chorda_Tympani"), std::size_t(419 + 3));  // 150 125 249: blue 29 - 36 wrapped
    QCOMPARE(voxelsOf(*lt, "Malleus"), std::size_t(1468 + 1));
    const Warning* unknown = warning(*lt, "unknown-colors");
    QVERIFY(unknown);
    QVERIFY2(unknown->message.find("3 colour(s)") != std::string::npos && unknown->message.find("56 voxels") != std::string::npos &&
                 unknown->message.find("RGBA 99 70 6 254 (53 voxels)") != std::string::npos,
             unknown->message.c_str());
    for (const auto& d : {rt, lt}) {
      const auto counts = d->segmentation->voxelCounts();
      for (std::size_t s = 0; s < counts.size(); ++s) {
        QVERIFY2(counts[s] >= 30, d->segmentation->segments()[s].name.c_str());
        QVERIFY2(d->segmentation->segments()[s].name.rfind("Segment_", 0) != 0, d->segmentation->segments()[s].name.c_str());
      }
    }
  }

 private:
  static const char* key(const std::string& name) { return tissueMaterialKey(defaultTissueMaterial(name)); }
};

QTEST_APPLESS_MAIN(TestSegmentMaterials)
#include "test_segment_materials.moc"
