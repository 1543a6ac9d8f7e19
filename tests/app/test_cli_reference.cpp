// fivrs-cli reference and metrics --reference (INTERFACES.md), in-process, on sessions drilled by
// `fivrs-cli drill` scripts: the reference holds exactly each voxel's share of the recordings
// that removed it (counted here from removedMaskAt), the final product's numbers match a count
// of the masks, a session against itself scores Dice 1, every error is one sentence and exit 2;
// then the same on the real ear3 anatomy with three overlapping strokes.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <iostream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../sim/DrillFixtures.h"
#include "ReplayFixtures.h"
#include "CliCapture.h"
#include "app/cli/DrillCommand.h"
#include "app/cli/MetricsCommand.h"
#include "app/cli/ReferenceCommand.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/recording/SessionReader.h"
#include "io/replay/ReplayCarving.h"

using namespace fivrs;

namespace {

using Run = fivrs::test::CliRun;
template <typename F> Run capture(F&& command) { return fivrs::test::captureCli(std::forward<F>(command)); }

// A 2 mm burr along +x through the face x = 0 at (y, z), and out again.
std::string strokeAt(double y, double z, double fromX, double toX) {
  std::ostringstream s;
  s << R"({"rate_hz": 1000, "waypoints": [)"
    << R"({"t": 0, "tip": [)" << fromX << ", " << y << ", " << z
    << R"(], "axis": [-1, 0, 0], "drill_on": true, "burr_mm": 2, "burr_type": "cutting", "speed": 1},)"
    << R"({"t": 2.5, "tip": [)" << toX << ", " << y << ", " << z << R"(], "drill_on": true, "speed": 1},)"
    << R"({"t": 3, "tip": [)" << fromX << ", " << y << ", " << z << R"(], "drill_on": false, "speed": 0}]})";
  return s.str();
}

// Per voxel, how many of the recordings removed it (removedMaskAt, as replay shows them).
std::vector<int> removalCounts(const std::vector<std::string>& recordings, const ImageGeometry& g) {
  std::vector<int> counts(g.voxelCount(), 0);
  for (const std::string& r : recordings) {
    const auto mask = recording::removedMaskAt(recording::readRecording(r), g);
    for (std::size_t v = 0; v < mask.size(); ++v) counts[v] += mask[v] != 0;
  }
  return counts;
}

std::shared_ptr<Volume> readFloat(const std::string& path) {
  const LoadResult r = loadDataSource(path);
  if (!r.ok()) return nullptr;
  return r.datasets.front()->image;
}

}  // namespace

class TestCliReference : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::shared_ptr<Dataset> block_;
  std::string path(const std::string& name) { return QDir(dir_.path()).filePath(QString::fromStdString(name)).toStdString(); }

  void writeText(const std::string& name, const std::string& text) {
    QFile f(QString::fromStdString(path(name)));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text.data(), qint64(text.size()));
  }

  void drill(const std::string& anatomy, const std::string& script, const std::string& out) {
    const Run d = capture([&] { return runDrill({anatomy, "--scenario", path(script), "--out", path(out), "--json"}); });
    QVERIFY2(d.rc == 0, d.err.c_str());
  }

  nlohmann::json metricsJson(const std::string& rec, const std::string& reference) {
    const Run m = capture([&] { return runMetrics({path(rec), "--reference", path(reference), "--json"}); });
    if (m.rc != 0) qWarning("%s", m.err.c_str());
    return m.rc == 0 ? nlohmann::json::parse(m.out) : nlohmann::json();
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // The block with its nerve bar at z 6.5..7 (x >= 2): strokes at z = 5 pass 0.5 mm below it.
    block_ = test::writeBlockAnatomy(path("block.seg.nrrd"));
    const double ys[3] = {4.2, 5.0, 5.8};  // 0.8 mm apart: 2 mm wide cuts overlapping pairwise
    for (int s = 0; s < 3; ++s) {
      writeText("s" + std::to_string(s) + ".json", strokeAt(ys[s], 5, -3, 4));
      drill(path("block.seg.nrrd"), "s" + std::to_string(s) + ".json", "rec" + std::to_string(s));
    }
    // The same stroke on a coarser block: another anatomy, another grid.
    std::string error;
    QVERIFY2(writeDataset(*test::makeBlock(10.0, 0.5), path("coarse.seg.nrrd"), &error), error.c_str());
    drill(path("coarse.seg.nrrd"), "s1.json", "coarse");
  }

  void referenceHoldsEachVoxelsShareOfTheRecordings() {
    const std::vector<std::string> recs = {path("rec0"), path("rec1"), path("rec2")};
    const Run r = capture([&] { return runReference({recs[0], recs[1], recs[2], "--out", path("expert.nrrd")}); });
    QVERIFY2(r.rc == 0, r.err.c_str());
    QCOMPARE(r.out, path("expert.nrrd") + "\n");
    const auto ref = readFloat(path("expert.nrrd"));
    QVERIFY(ref);
    QCOMPARE(ref->scalarType(), ScalarType::Float32);
    QVERIFY(ref->geometry().sameGrid(block_->geometry(), 1e-9));
    const std::vector<int> counts = removalCounts(recs, block_->geometry());
    const float* f = ref->data<float>();
    std::set<int> seen;
    for (std::size_t v = 0; v < counts.size(); ++v) {
      if (f[v] != float(double(counts[v]) / 3.0)) QFAIL(qPrintable(QString("voxel %1: %2, counted %3 of 3").arg(v).arg(f[v]).arg(counts[v])));
      seen.insert(counts[v]);
    }
    QCOMPARE(seen, (std::set<int>{0, 1, 2, 3}));  // the strokes overlap in pairs and all three
  }

  void finalProductMatchesACountOfTheMasks() {
    const nlohmann::json j = metricsJson("rec0", "expert.nrrd");
    QVERIFY(j.contains("final_product"));
    QVERIFY(j.contains("procedure_time_s") && j.contains("removed_volume_mm3"));  // the metrics are all still there
    const nlohmann::json& fp = j["final_product"];
    const std::vector<int> counts = removalCounts({path("rec0"), path("rec1"), path("rec2")}, block_->geometry());
    const auto mine = recording::removedMaskAt(recording::readRecording(path("rec0")), block_->geometry());
    std::size_t r = 0, e = 0, both = 0;
    for (std::size_t v = 0; v < counts.size(); ++v) {
      const bool inR = mine[v] != 0, inE = counts[v] >= 2;  // at least half of three
      r += inR, e += inE, both += inR && inE;
    }
    const double voxel = 0.25 * 0.25 * 0.25;
    QVERIFY(both > 0 && both < r);
    QCOMPARE(fp["dice"].get<double>(), 2.0 * double(both) / double(r + e));
    QCOMPARE(fp["removed_outside_mm3"].get<double>(), double(r - both) * voxel);
    QCOMPARE(fp["expert_volume_mm3"].get<double>(), double(e) * voxel);
    // The burr's closest approach to the nerve, as the recording measured it: the stroke's top
    // (z = 6) lies 0.5 mm below the bar's face, minus half a voxel of the bar's voxel centres.
    QVERIFY(!fp.contains("notes"));
    const double nerve = fp["closest_critical_mm"]["Facial nerve"].get<double>();
    const recording::Recording rec = recording::readRecording(path("rec0"));
    double best = 1e9;
    for (std::size_t row = 0; row < rec.criticalDistance.time.size(); ++row) best = std::min(best, double(rec.criticalDistance.at(row, 0)));
    QCOMPARE(nerve, best);
    QVERIFY2(nerve > 0.0 && nerve < 1.0, qPrintable(QString::number(nerve)));
  }

  void aSessionAgainstItselfScoresDiceOne() {
    QCOMPARE(capture([&] { return runReference({path("rec1"), "--out", path("self.nrrd")}); }).rc, 0);
    const nlohmann::json j = metricsJson("rec1", "self.nrrd");
    QVERIFY(j.contains("final_product"));
    QCOMPARE(j["final_product"]["dice"].get<double>(), 1.0);
    QCOMPARE(j["final_product"]["removed_outside_mm3"].get<double>(), 0.0);
    QVERIFY(std::abs(j["final_product"]["expert_volume_mm3"].get<double>() - j["removed_volume_mm3"].get<double>()) < 1e-9);
    // The text form says the same.
    const Run t = capture([&] { return runMetrics({path("rec1"), "--reference", path("self.nrrd")}); });
    QCOMPARE(t.rc, 0);
    QVERIFY2(t.out.find("final product dice: 1.000") != std::string::npos, t.out.c_str());
  }

  void errorsAreOneSentenceAndExitTwo() {
    const auto expectError = [&](const std::vector<std::string>& args, bool reference, const std::string& says) {
      const Run r = capture([&] { return reference ? runReference(args) : runMetrics(args); });
      QCOMPARE(r.rc, 2);
      QVERIFY2(r.err.rfind("error: ", 0) == 0 && r.err.find(says) != std::string::npos, r.err.c_str());
      QCOMPARE(std::count(r.err.begin(), r.err.end(), '\n'), 1L);
    };
    if (!QFile::exists(QString::fromStdString(path("expert.nrrd"))))
      QCOMPARE(capture([&] { return runReference({path("rec0"), "--out", path("expert.nrrd")}); }).rc, 0);
    // A recording that is not there, one of another anatomy (named), an output that is no .nrrd.
    expectError({path("rec0"), path("missing"), "--out", path("x.nrrd")}, true, path("missing") + ": no such file");
    expectError({path("rec0"), path("coarse"), "--out", path("x.nrrd")}, true, path("coarse") + ": recorded on the anatomy");
    expectError({path("rec0"), "--out", path("x.seg.nrrd")}, true, "plain .nrrd");
    expectError({path("rec0")}, true, "needs --out");
    expectError({"--out", path("x.nrrd")}, true, "needs one or more REC");
    QVERIFY(!QFileInfo::exists(QString::fromStdString(path("x.nrrd"))));
    QVERIFY(!QFileInfo::exists(QString::fromStdString(path("x.seg.nrrd"))));
    // metrics: a missing reference, a reference of another grid, a file that is not a reference.
    expectError({path("rec0"), "--reference", path("missing.nrrd"), "--json"}, false, "missing.nrrd");
    expectError({path("coarse"), "--reference", path("expert.nrrd"), "--json"}, false,
                path("expert.nrrd") + ": the reference lies on a grid of 40x40x40");
    expectError({path("rec0"), "--reference", path("block.seg.nrrd"), "--json"}, false, "not an expert reference");
    expectError({path("rec0"), "--reference"}, false, "--reference needs a value");
    expectError({path("rec0"), "--reference", path("expert.nrrd"), "--csv"}, false, "not in the CSV");
  }

  void realAnatomyThreeOverlappingStrokes() {
    const std::string adf = FIVRS_SHARED_DATA_DIR "/fivrs-ear3-171/ADF/volume_171.yaml";
    if (!QFileInfo::exists(QString::fromStdString(adf))) QSKIP("the FIVRS ear3 data set is not there");
    // ear3's face y = 0 is solid bone 7 mm deep around x 42.3, z 34.4: three strokes along +y,
    // 0.8 mm apart in x, as three experts might open the same cavity.
    const double xs[3] = {41.5, 42.3, 43.1};
    std::vector<std::string> recs;
    for (int s = 0; s < 3; ++s) {
      std::ostringstream json;
      json << R"({"rate_hz": 1000, "waypoints": [)"
           << R"({"t": 0, "tip": [)" << xs[s]
           << R"(, -3, 34.4], "axis": [0, -1, 0], "drill_on": true, "burr_mm": 2, "burr_type": "cutting", "speed": 1},)"
           << R"({"t": 2.5, "tip": [)" << xs[s] << R"(, 4, 34.4], "drill_on": true, "speed": 1},)"
           << R"({"t": 3, "tip": [)" << xs[s] << R"(, -3, 34.4], "drill_on": false, "speed": 0}]})";
      const std::string name = "ear" + std::to_string(s);
      writeText(name + ".json", json.str());
      drill(adf, name + ".json", name);
      recs.push_back(path(name));
    }
    const Run r = capture([&] { return runReference({recs[0], recs[1], recs[2], "--out", path("ear.nrrd")}); });
    QVERIFY2(r.rc == 0, r.err.c_str());
    const auto ref = readFloat(path("ear.nrrd"));
    QVERIFY(ref);
    const LoadResult anatomy = loadDataSource(adf);
    QVERIFY(anatomy.ok());
    const ImageGeometry& g = anatomy.datasets.front()->geometry();
    QVERIFY(ref->geometry().sameGrid(g, 1e-9));
    const float* f = ref->data<float>();
    std::set<float> values;
    std::size_t atLeastHalf = 0;
    for (std::size_t v = 0; v < ref->voxelCount(); ++v) {
      values.insert(f[v]);
      atLeastHalf += f[v] >= 0.5f;
    }
    QCOMPARE(values, (std::set<float>{0.0f, 1.0f / 3, 2.0f / 3, 1.0f}));

    const nlohmann::json j = metricsJson("ear1", "ear.nrrd");
    QVERIFY(j.contains("final_product"));
    const nlohmann::json& fp = j["final_product"];
    for (const char* key : {"dice", "removed_outside_mm3", "expert_volume_mm3", "closest_critical_mm"})
      QVERIFY2(fp.contains(key), key);
    // The middle stroke lies inside the other two's union: nearly all of it is in the cavity.
    const double dice = fp["dice"].get<double>();
    QVERIFY2(dice > 0.8 && dice < 1.0, qPrintable(QString::number(dice)));
    QVERIFY(fp["removed_outside_mm3"].get<double>() >= 0);
    QVERIFY(std::abs(fp["expert_volume_mm3"].get<double>() - double(atLeastHalf) * g.voxelVolumeMm3()) < 1e-9);
    // Every critical structure of ear3 was measured by the recording; the sinus is the nearest.
    std::size_t critical = 0;
    for (const Segment& s : anatomy.datasets.front()->segmentation->segments()) critical += s.critical;
    QCOMPARE(fp["closest_critical_mm"].size(), critical);
    double nearest = 1e9;
    std::string nearestName;
    for (const auto& [name, mm] : fp["closest_critical_mm"].items())
      if (mm.get<double>() < nearest) nearest = mm.get<double>(), nearestName = name;
    QCOMPARE(nearestName, std::string("Sinus_+_Dura"));
    QVERIFY2(nearest > 0 && nearest < 10, qPrintable(QString::number(nearest)));
  }
};

QTEST_GUILESS_MAIN(TestCliReference)
#include "test_cli_reference.moc"
