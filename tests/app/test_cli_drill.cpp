// fivrs-cli drill / replay / render --carve (INTERFACES.md), in-process: a scripted stroke into a
// bone block is recorded, replays to exactly the simulation's own result, and carves the render.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "CliCapture.h"
#include "app/cli/DrillCommand.h"
#include "ImageCompare.h"
#include "app/cli/MetricsCommand.h"
#include "app/cli/RenderCommand.h"
#include "app/cli/ReplayCommand.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/Sha256.h"
#include "io/recording/SessionReader.h"
#include "../sim/DrillFixtures.h"

namespace {

using Run = fivrs::test::CliRun;
template <typename F> Run capture(F&& command) { return fivrs::test::captureCli(std::forward<F>(command)); }

std::string sha(const std::string& path) {
  const fivrs::LoadResult r = fivrs::loadDataSource(path);
  return r.ok() ? fivrs::sha256Hex(r.datasets.front()->image->bytes().data(), r.datasets.front()->image->bytes().size()) : "";
}

}  // namespace

class TestCliDrill : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::string path(const char* name) { return QDir(dir_.path()).filePath(name).toStdString(); }

 private slots:
  void initTestCase() {
    std::string error;
    QVERIFY2(fivrs::writeDataset(*fivrs::test::makeBlock(10.0, 0.25), path("block.seg.nrrd"), &error), error.c_str());
    QFile s(QString::fromStdString(path("stroke.json")));
    QVERIFY(s.open(QIODevice::WriteOnly));
    // In through the face x = 0 to x = 4 at the centre, a second of dwell, a burr change.
    s.write(R"({"rate_hz": 1000, "waypoints": [
      {"t": 0, "tip": [-3, 5, 5], "axis": [-1, 0, 0], "drill_on": true, "burr_mm": 2, "burr_type": "cutting", "speed": 1},
      {"t": 3, "tip": [4, 5, 5], "drill_on": true, "speed": 1},
      {"t": 4, "tip": [4, 5, 5], "drill_on": false, "burr_mm": 4, "speed": 0},
      {"t": 4.5, "tip": [-3, 5, 5]}]})");
  }

  void drillRecordsAndReplaysExactly() {
    const Run d = capture([&] {
      return runDrill({path("block.seg.nrrd"), "--scenario", path("stroke.json"), "--out", path("rec"),
                       "--save-result", path("sim.seg.nrrd"), "--batch-seconds", "2", "--json"});
    });
    QVERIFY2(d.rc == 0, d.err.c_str());
    const nlohmann::json summary = nlohmann::json::parse(d.out);
    const double removed = summary["removed_volume_mm3"].get<double>();
    // A 2 mm burr 4 mm deep: pi r^2 L + 2/3 pi r^3.
    const double expected = 3.14159265 * 4 + 2.0 / 3 * 3.14159265;
    QVERIFY2(std::abs(removed / expected - 1) < 0.05, d.out.c_str());
    QCOMPARE(int(summary["files"].size()), 3);  // 4.5 s in 2 s batches
    QCOMPARE(summary["ticks"].get<int>(), 4501);
    QVERIFY(summary["removed"].contains("Bone"));

    const fivrs::recording::Recording rec = fivrs::recording::readRecording(path("rec"));
    QCOMPARE(rec.files.size(), std::size_t(3));
    QCOMPARE(uint64_t(rec.removals.size()), summary["removed"]["Bone"]["voxels"].get<uint64_t>());
    for (std::size_t i = 0; i < rec.removals.size(); ++i) QCOMPARE(rec.removals[i].eventIndex, uint64_t(i));
    QVERIFY(rec.burrChanges.size() >= 2);

    const Run r = capture([&] { return runReplay({path("rec"), "--out", path("replay.seg.nrrd")}); });
    QVERIFY2(r.rc == 0, r.err.c_str());
    QCOMPARE(sha(path("replay.seg.nrrd")), sha(path("sim.seg.nrrd")));
    QVERIFY(sha(path("replay.seg.nrrd")) != sha(path("block.seg.nrrd")));
    // Half way through the stroke less is gone than at the end.
    QCOMPARE(capture([&] { return runReplay({path("rec"), "--out", path("half.seg.nrrd"), "--until", "1.5"}); }).rc, 0);
    QVERIFY(sha(path("half.seg.nrrd")) != sha(path("replay.seg.nrrd")));
  }

  void metricsDescribeTheRecordedStroke() {
    const Run m = capture([&] { return runMetrics({path("rec"), "--json"}); });
    QVERIFY2(m.rc == 0, m.err.c_str());
    const nlohmann::json j = nlohmann::json::parse(m.out);
    // The scripted device path: 7 mm in, 7 mm back out.
    QVERIFY2(std::abs(j["path_length_mm"].get<double>() - 14.0) < 0.01, m.out.c_str());
    QVERIFY(std::abs(j["procedure_time_s"].get<double>() - 4.5) < 0.01);
    QVERIFY(j["drilling_time_s"].get<double>() > 1.0 && j["drilling_time_s"].get<double>() < 4.0);
    QVERIFY(j["stroke_count"].get<int>() >= 1);
    QVERIFY(j["max_force_n"].get<double>() > 0);
    QVERIFY(j["removed"].contains("Bone"));
    QVERIFY(j.contains("burr_time_fractions"));
    const Run csv = capture([&] { return runMetrics({path("rec"), "--csv"}); });
    QCOMPARE(csv.rc, 0);
    QVERIFY(QString::fromStdString(csv.out).contains("path_length_mm"));
  }

  void renderCarvesTheRecordedRemovals() {
    const std::string plain = path("plain.png"), carved = path("carved.png");
    const std::vector<std::string> common{"--size", "128x128", "--azimuth", "-90"};
    std::vector<std::string> a{path("block.seg.nrrd"), "--out", plain}, b{path("block.seg.nrrd"), "--out", carved, "--carve", path("rec")};
    a.insert(a.end(), common.begin(), common.end());
    b.insert(b.end(), common.begin(), common.end());
    QCOMPARE(capture([&] { return runRender(a); }).rc, 0);
    const Run c = capture([&] { return runRender(b); });
    QVERIFY2(c.rc == 0, c.err.c_str());
    QVERIFY(fivrs::test::compareImages(QImage(QString::fromStdString(plain)), QImage(QString::fromStdString(carved))).meanAbsDiff > 0.5);
  }

  void drillsARealCtWithoutSegmentation() {
    // CTChest4 (3D Slicer's sample, no segmentation): a 6 mm burr through the chest wall removes
    // soft tissue (material from Hounsfield units), says no critical structure is known, records,
    // and the replay of that recording gives the same removals.
    const std::string ct = std::string(FIVRS_SHARED_DATA_DIR) + "/slicer-segmentation/CTChest4.nrrd";
    {
      QFile s(QString::fromStdString(path("ct.json")));
      QVERIFY(s.open(QIODevice::WriteOnly));
      s.write(R"({"rate_hz": 1000, "waypoints": [
        {"t": 0, "tip": [0, -185, -170], "axis": [0, -1, 0], "drill_on": true, "burr_mm": 6, "burr_type": "cutting", "speed": 1},
        {"t": 6, "tip": [0, -60, -170], "drill_on": true, "speed": 1},
        {"t": 6.5, "tip": [0, -60, -170], "drill_on": false, "speed": 0}]})");
    }
    const Run d = capture([&] {
      return runDrill({ct, "--scenario", path("ct.json"), "--out", path("ctrec"), "--save-result", path("ct-drilled.seg.nrrd"), "--json"});
    });
    QVERIFY2(d.rc == 0, d.err.c_str());
    QVERIFY2(d.err.find("no critical structures are known") != std::string::npos, d.err.c_str());
    const auto j = nlohmann::json::parse(d.out);
    QVERIFY2(j["removed"].contains("Soft tissue (CT up to 300 HU)"), d.out.c_str());
    QVERIFY(j["removed_volume_mm3"].get<double>() > 100.0);
    QCOMPARE(j["warnings"].get<int>(), 0);
    const fivrs::LoadResult drilled = fivrs::loadDataSource(path("ct-drilled.seg.nrrd"));
    QVERIFY2(drilled.ok(), drilled.error.c_str());
    QVERIFY(drilled.datasets.front()->hasSegments());

    // An edited table is used; a broken one is refused with the field named.
    {
      QFile t(QString::fromStdString(path("table.json")));
      QVERIFY(t.open(QIODevice::WriteOnly));
      t.write(R"({"classes": [{"name": "Everything", "min_hu": -1000, "hardness": 0.5}]})");
      QFile b(QString::fromStdString(path("broken.json")));
      QVERIFY(b.open(QIODevice::WriteOnly));
      b.write(R"({"classes": [{"name": "x", "min_hu": 0}]})");
    }
    const Run edited = capture([&] {
      return runDrill({ct, "--scenario", path("ct.json"), "--out", path("ctrec2"), "--ct-materials", path("table.json"), "--json"});
    });
    QVERIFY2(edited.rc == 0, edited.err.c_str());
    QVERIFY2(nlohmann::json::parse(edited.out)["removed"].contains("Everything (CT up to any HU)"), edited.out.c_str());
    const Run broken = capture([&] {
      return runDrill({ct, "--scenario", path("ct.json"), "--out", path("ctrec3"), "--ct-materials", path("broken.json")});
    });
    QCOMPARE(broken.rc, 2);
    QVERIFY2(broken.err.find("broken.json") != std::string::npos && broken.err.find("hardness") != std::string::npos,
             broken.err.c_str());
  }

  void drillsTheRealChestCtUnderItsSegmentationByDensity() {
    // 3D Slicer's segmentation made on CTChest4, put on it with --segmentation: a 6 mm burr from
    // behind into the thoracic spine cuts bone whose hardness follows the CT (hardness_from_ct),
    // and --uniform-hardness, which gives every voxel its segment's hardness, removes another
    // volume with the same stroke.
    const std::string dir = std::string(FIVRS_SHARED_DATA_DIR) + "/slicer-segmentation/";
    const fivrs::LoadResult seg = fivrs::loadDataSource(dir + "Segmentation.seg.nrrd");
    QVERIFY2(seg.ok(), seg.error.c_str());
    const fivrs::Dataset& labels = *seg.datasets.front();
    int spine = -1;
    for (const fivrs::Segment& s : labels.segmentation->segments())
      if (s.name == "thoracic vertebral column") spine = s.labelValue;
    QVERIFY(spine > 0);
    // The spine's centre (LPS), and a stroke to it from 60 mm behind (posterior is +y in LPS).
    const fivrs::ImageGeometry& g = labels.geometry();
    double c[3] = {0, 0, 0};
    std::size_t n = 0;
    const uint8_t* lab = labels.segmentation->layer(0).data<uint8_t>();
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i)
          if (lab[g.linearIndex(i, j, k)] == spine) {
            const fivrs::Vec3 p = g.indexToPhysical({double(i), double(j), double(k)});
            for (int a = 0; a < 3; ++a) c[a] += p[a];
            ++n;
          }
    QVERIFY(n > 100);
    for (double& x : c) x /= double(n);
    {
      QFile s(QString::fromStdString(path("spine.json")));
      QVERIFY(s.open(QIODevice::WriteOnly));
      s.write(QString(R"({"rate_hz": 1000, "waypoints": [
        {"t": 0, "tip": [%1, %2, %3], "axis": [0, 1, 0], "drill_on": true, "burr_mm": 6, "burr_type": "cutting", "speed": 1},
        {"t": 6, "tip": [%1, %4, %3], "drill_on": true, "speed": 1},
        {"t": 6.5, "tip": [%1, %4, %3], "drill_on": false, "speed": 0}]})")
                  .arg(c[0]).arg(c[1] + 60).arg(c[2]).arg(c[1])
                  .toUtf8());
    }
    auto drill = [&](const char* out, bool uniform) {
      std::vector<std::string> args{dir + "CTChest4.nrrd", "--segmentation", dir + "Segmentation.seg.nrrd", "--scenario",
                                    path("spine.json"), "--out", path(out), "--json"};
      if (uniform) args.push_back("--uniform-hardness");
      return capture([&] { return runDrill(args); });
    };
    const Run byDensity = drill("spine-density", false), uniform = drill("spine-uniform", true);
    QVERIFY2(byDensity.rc == 0 && uniform.rc == 0, (byDensity.err + uniform.err).c_str());
    const auto a = nlohmann::json::parse(byDensity.out), b = nlohmann::json::parse(uniform.out);
    QVERIFY2(a["hardness_from_ct"].get<bool>() && !b["hardness_from_ct"].get<bool>(), (byDensity.out + uniform.out).c_str());
    QVERIFY2(a["removed"].contains("thoracic vertebral column"), byDensity.out.c_str());
    const double boneA = a["removed"]["thoracic vertebral column"]["volume_mm3"].get<double>();
    const double boneB = b["removed"]["thoracic vertebral column"]["volume_mm3"].get<double>();
    qInfo("spine removed: %.1f mm3 with the CT's density, %.1f mm3 uniform", boneA, boneB);
    QVERIFY2(boneA > 0 && std::abs(boneA / boneB - 1) > 0.01, qPrintable(QString("%1 vs %2 mm3").arg(boneA).arg(boneB)));

    const Run wrong = capture([&] {
      return runDrill({dir + "CTChest4.nrrd", "--segmentation", path("missing.seg.nrrd"), "--scenario", path("spine.json"),
                       "--out", path("spine-x")});
    });
    QCOMPARE(wrong.rc, 2);
    QVERIFY2(wrong.err.find("missing.seg.nrrd") != std::string::npos, wrong.err.c_str());
  }

  void badInputIsOneErrorLine() {
    const Run noScenario = capture([&] { return runDrill({path("block.seg.nrrd"), "--out", path("x")}); });
    QCOMPARE(noScenario.rc, 2);
    QVERIFY(QString::fromStdString(noScenario.err).contains("--scenario"));
    // (fivrs-cli's main turns an exception into one "error:" line and exit code 2.)
    const Run badReplay = capture([&] {
      try {
        return runReplay({path("nothing-here"), "--out", path("y.seg.nrrd")});
      } catch (const std::exception& e) {
        std::cerr << e.what();
        return 2;
      }
    });
    QCOMPARE(badReplay.rc, 2);
    QVERIFY2(QString::fromStdString(badReplay.err).contains("nothing-here"), badReplay.err.c_str());
    // A file where the recording folder should be: told, nothing else is lost.
    QFile blocker(QString::fromStdString(path("blocker")));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const Run blocked = capture([&] {
      return runDrill({path("block.seg.nrrd"), "--scenario", path("stroke.json"), "--out", path("blocker/rec")});
    });
    QCOMPARE(blocked.rc, 2);
    QVERIFY(QString::fromStdString(blocked.err).contains("blocker"));
  }
};

QTEST_GUILESS_MAIN(TestCliDrill)
#include "test_cli_drill.moc"
