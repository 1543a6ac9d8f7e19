// fivrs-cli study (INTERFACES.md), in-process: three short sessions recorded by `drill` into
// folders at two depths under one study folder (two participants, one of them with a comma and a
// quote in the pseudonym, so the CSV must quote), a participants file giving their groups; the
// table has one row per session, the fixed columns, and every metric with exactly the value
// `metrics --json` gives for that session. Also: a participants file without a group column is
// refused with its name, and a folder with no recording is an error.
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "CliCapture.h"
#include "app/cli/DrillCommand.h"
#include "app/cli/MetricsCommand.h"
#include "app/cli/StudyCommand.h"
#include "io/DatasetWriter.h"
#include "../sim/DrillFixtures.h"

namespace {

using Run = fivrs::test::CliRun;
template <typename F> Run capture(F&& command) { return fivrs::test::captureCli(std::forward<F>(command)); }

// RFC 4180 records (quoted fields may hold commas, quotes and line breaks).
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') rows.back().back() += '"', ++i;
      else if (c == '"') quoted = false;
      else rows.back().back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') rows.back().emplace_back();
    else if (c == '\n') rows.emplace_back(1);
    else rows.back().back() += c;
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

}  // namespace

class TestCliStudy : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::string path(const char* name) { return QDir(dir_.path()).filePath(name).toStdString(); }
  const std::string oddName_ = "P-2, \"left\"";

 private slots:
  void initTestCase() {
    std::string error;
    QVERIFY2(fivrs::writeDataset(*fivrs::test::makeBlock(6.0, 0.25), path("block.seg.nrrd"), &error), error.c_str());
    // Two strokes of different lengths, so the sessions' metrics differ.
    for (const auto& [name, depth] : {std::pair{"short.json", 1}, std::pair{"long.json", 3}}) {
      std::ofstream(path(name)) << R"({"rate_hz": 1000, "waypoints": [
        {"t": 0, "tip": [-2, 3, 3], "axis": [-1, 0, 0], "drill_on": true, "burr_mm": 2, "burr_type": "cutting", "speed": 1},
        {"t": 1.5, "tip": [)" << depth << R"(, 3, 3], "drill_on": true, "speed": 1},
        {"t": 2, "tip": [-2, 3, 3], "drill_on": false}]})";
    }
    QDir(dir_.path()).mkpath("study/site a/day1");
    const std::vector<std::vector<std::string>> runs{
        {path("block.seg.nrrd"), "--scenario", path("short.json"), "--out", path("study/site a/day1/s1"), "--participant", "P-1"},
        {path("block.seg.nrrd"), "--scenario", path("long.json"), "--out", path("study/site a/s2"), "--participant", oddName_},
        {path("block.seg.nrrd"), "--scenario", path("long.json"), "--out", path("study/s3"), "--participant", "P-1"}};
    for (const auto& args : runs) {
      const Run r = capture([&] { return runDrill(args); });
      QVERIFY2(r.rc == 0, r.err.c_str());
    }
    std::ofstream(path("participants.csv")) << "group,participant\nresident,P-1\n\"attending, ENT\",\"P-2, \"\"left\"\"\"\n";
  }

  void tableHasOneRowPerSessionWithEveryMetric() {
    const Run s = capture([&] {
      return runStudy({path("study"), "--out", path("table.csv"), "--participants", path("participants.csv")});
    });
    QVERIFY2(s.rc == 0, (s.out + s.err).c_str());
    std::ifstream in(path("table.csv"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto rows = parseCsv(text);
    QCOMPARE(rows.size(), std::size_t(4));
    const std::vector<std::string>& header = rows[0];
    const std::vector<std::string> fixed{"session_id", "participant", "group", "anatomy", "trial", "start_utc"};
    QVERIFY(std::equal(fixed.begin(), fixed.end(), header.begin()));
    std::map<std::string, std::size_t> column;
    for (std::size_t c = 0; c < header.size(); ++c) column[header[c]] = c;
    for (const char* metric : {"procedure_time_s", "path_length_mm", "stroke_count", "removed_volume_mm3",
                               "critical_violations", "removed_voxels:Bone"})
      QVERIFY2(column.count(metric), metric);

    const char* folders[] = {"study/s3", "study/site a/day1/s1", "study/site a/s2"};
    int seen = 0;
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const auto& row = rows[r];
      QCOMPARE(row.size(), header.size());
      const std::string participant = row[column["participant"]];
      QCOMPARE(participant, r == 3 ? oddName_ : std::string("P-1"));
      QCOMPARE(row[column["group"]], participant == oddName_ ? std::string("attending, ENT") : std::string("resident"));
      QCOMPARE(row[column["anatomy"]], std::string("block.seg.nrrd"));
      QVERIFY(row[column["trial"]].empty());
      QVERIFY(QDateTime::fromString(QString::fromStdString(row[column["start_utc"]]), Qt::ISODate).isValid());
      // Rows come in the order of their folders' paths (session ids made from the start second
      // may repeat across folders); the row is that folder's session, with the numbers
      // `metrics --json` gives for it.
      const std::string folder = path(folders[r - 1]);
      const QStringList files = QDir(QString::fromStdString(folder)).entryList({"*.h5"}, QDir::Files);
      QVERIFY(!files.isEmpty());
      QVERIFY2(files.front().startsWith(QString::fromStdString(row[0]) + "_"), row[0].c_str());
      const Run m = capture([&] { return runMetrics({folder, "--json"}); });
      QVERIFY2(m.rc == 0, m.err.c_str());
      const nlohmann::json j = nlohmann::json::parse(m.out);
      for (const char* metric : {"procedure_time_s", "drilling_time_s", "path_length_mm", "mean_velocity_mm_s",
                                 "mean_jerk_mm_s3", "max_force_n", "removed_volume_mm3"}) {
        const double table = std::stod(row[column[metric]]);
        const double json = j[metric].get<double>();
        QVERIFY2(std::abs(table - json) <= 1e-9 * std::max(1.0, std::abs(json)),
                 (std::string(metric) + ": " + row[column[metric]] + " in the table, " + j[metric].dump() + " from metrics").c_str());
      }
      QCOMPARE(std::stoll(row[column["removed_voxels:Bone"]]), j["removed"]["Bone"]["voxels"].get<long long>());
      QCOMPARE(std::stoll(row[column["stroke_count"]]), j["stroke_count"].get<long long>());
      ++seen;
    }
    QCOMPARE(seen, 3);
    // Rows in the order of their folders' paths: s3 (the deep stroke), site a/day1/s1 (the short
    // one), site a/s2; the deep stroke removed more.
    QVERIFY(std::stod(rows[1][column["removed_volume_mm3"]]) > std::stod(rows[2][column["removed_volume_mm3"]]));
  }

  void badInputIsRefusedWithItsName() {
    std::ofstream(path("nogroup.csv")) << "participant,site\nP-1,a\n";
    const Run a = capture([&] {
      return runStudy({path("study"), "--out", path("t2.csv"), "--participants", path("nogroup.csv")});
    });
    QVERIFY(a.rc != 0);
    QVERIFY2(a.err.find("nogroup.csv") != std::string::npos && a.err.find("group") != std::string::npos, a.err.c_str());
    QDir(dir_.path()).mkpath("empty");
    const Run b = capture([&] { return runStudy({path("empty"), "--out", path("t3.csv")}); });
    QVERIFY(b.rc != 0);
    QVERIFY2(b.err.find("no readable recorded session") != std::string::npos, b.err.c_str());
    const Run c = capture([&] { return runStudy({path("study"), "--out", path("t.parquet")}); });
    QVERIFY2(c.rc != 0 && c.err.find(".csv") != std::string::npos, c.err.c_str());
  }
};

QTEST_GUILESS_MAIN(TestCliStudy)
#include "test_cli_study.moc"
