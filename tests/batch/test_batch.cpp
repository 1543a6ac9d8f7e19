// fivrs-cli batch (INTERFACES.md), in-process through runBatchWith, with the real fivrs-cli as
// the jobs' program: a convert job (its output path with a space and a quote), a metrics job and
// a metrics job whose recording is missing. Locally with two workers and on a real one-node
// Slurm (tests/support/SlurmCluster.h): the failing job is listed with the end of its stderr,
// the recording is put in place and `--resume` runs only that job; both executors leave the same
// bytes (each job's stdout, the converted file). Also: the jobs file's errors, and the Slurm
// task script's quoting.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../app/CliCapture.h"
#include "app/cli/BatchCommand.h"
#include "batch/BatchJobs.h"
#include "batch/Process.h"
#include "batch/SlurmExecutor.h"
#include "io/DatasetWriter.h"
#include "sim/DrillFixtures.h"
#include "support/SlurmCluster.h"

namespace {

using Run = fivrs::test::CliRun;

Run batch(const std::vector<std::string>& args) {
  return fivrs::test::captureCli([&] { return runBatchWith(args, FIVRS_CLI); });
}

std::string bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll().toStdString() : std::string("(missing: ") + path.toStdString() + ")";
}

}  // namespace

class TestBatch : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString path(const QString& name) const { return QDir(dir_.path()).filePath(name); }

  // A batch folder `name` with its jobs.json: convert, metrics, metrics of a recording not there.
  QString makeBatch(const QString& name) {
    QDir(dir_.path()).mkpath(name + "/out dir");
    const QString folder = path(name);
    nlohmann::json jobs = {{"jobs",
                            {{{"kind", "convert"},
                              {"args", {"convert", path("block.seg.nrrd").toStdString(),
                                        (folder + "/out dir/it's.seg.nrrd").toStdString()}}},
                             {{"kind", "metrics"}, {"args", {"metrics", path("rec").toStdString(), "--json"}}},
                             {{"kind", "metrics"},
                              {"args", {"metrics", (folder + "/late").toStdString(), "--json"}}}}}};
    std::ofstream(QDir(folder).filePath("jobs.json").toStdString()) << jobs.dump(2);
    return QDir(folder).filePath("jobs.json");
  }

  // The first run: two done, job 2 failed with the reader's error; then resumed once its
  // recording is there: only job 2 runs. Returns the batch folder.
  void runAndResume(const QString& name, const std::vector<std::string>& executor, QString* batchFolder) {
    const QString jobs = makeBatch(name);
    std::vector<std::string> args{jobs.toStdString()};
    args.insert(args.end(), executor.begin(), executor.end());
    const Run first = batch(args);
    const nlohmann::json a = nlohmann::json::parse(first.out.empty() ? "{}" : first.out);
    QVERIFY2(first.rc == 1 && a.value("done", -1) == 2 && a["failed"].size() == 1, (first.out + first.err).c_str());
    QCOMPARE(a["failed"][0]["job"].get<int>(), 2);
    // The tail of the job's stderr: fivrs-cli's own error line about the missing recording.
    const std::string tail = a["failed"][0]["log_tail"].get<std::string>();
    QVERIFY2(tail.find("error:") != std::string::npos && tail.find("late") != std::string::npos, tail.c_str());
    QCOMPARE(a["skipped"].get<int>(), 0);

    // The recording arrives; --resume runs job 2 alone.
    QDir(path(name)).mkpath("late");
    for (const QString& f : QDir(path("rec")).entryList({"*.h5"}, QDir::Files))
      QVERIFY(QFile::copy(path("rec/" + f), path(name + "/late/" + f)));
    args.push_back("--resume");
    const Run second = batch(args);
    QVERIFY2(second.rc == 0, (second.out + second.err).c_str());
    const nlohmann::json b = nlohmann::json::parse(second.out);
    QCOMPARE(b["done"].get<int>(), 1);
    QCOMPARE(b["skipped"].get<int>(), 2);
    QVERIFY(b["failed"].empty());
    // A third --resume has nothing left to do.
    const nlohmann::json c = nlohmann::json::parse(batch(args).out);
    QCOMPARE(c["done"].get<int>(), 0);
    QCOMPARE(c["skipped"].get<int>(), 3);
    *batchFolder = path(name + "/jobs.batch");
  }

  QString localFolder_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    std::string error;
    QVERIFY2(fivrs::writeDataset(*fivrs::test::makeBlock(6.0, 0.25), path("block.seg.nrrd").toStdString(), &error),
             error.c_str());
    QFile s(path("stroke.json"));
    QVERIFY(s.open(QIODevice::WriteOnly));
    s.write(R"({"rate_hz": 1000, "waypoints": [
      {"t": 0, "tip": [-2, 3, 3], "axis": [-1, 0, 0], "drill_on": true, "burr_mm": 2, "burr_type": "cutting", "speed": 1},
      {"t": 1.5, "tip": [2, 3, 3], "drill_on": true, "speed": 1},
      {"t": 2, "tip": [-2, 3, 3], "drill_on": false}]})");
    s.close();
    const auto r = fivrs::batch::runCommand({FIVRS_CLI, "drill", path("block.seg.nrrd").toStdString(), "--scenario",
                                             path("stroke.json").toStdString(), "--out", path("rec").toStdString()});
    QVERIFY2(r.exitCode == 0, r.err.c_str());
  }

  void jobsFileErrorsNameTheProblem() {
    const auto refused = [&](const char* text, const char* expected) {
      std::ofstream(path("bad.json").toStdString(), std::ios::trunc) << text;
      const Run r = batch({path("bad.json").toStdString()});
      QVERIFY2(r.rc != 0 && r.err.find(expected) != std::string::npos && r.err.find("bad.json") != std::string::npos,
               (r.err + " (expected: " + expected + ")").c_str());
    };
    refused("{", "not JSON");
    refused(R"({"jobs": [{"kind": "render", "args": ["render", "x"]}]})", "kind 'render' is not one of");
    refused(R"({"jobs": [{"kind": "metrics", "args": ["convert", "a", "b"]}]})", "not with its kind 'metrics'");
    refused(R"({"jobs": []})", "holds no jobs");
    QVERIFY(batch({path("bad.json").toStdString(), "--executor", "cloud"}).err.find("local or slurm") != std::string::npos);
  }

  void taskScriptQuotesEveryWord() {
    const fivrs::batch::BatchState state(path("quoting/jobs.json").toStdString());
    const std::vector<fivrs::batch::Job> jobs{{"convert", {"convert", "a b", "it's $HOME `x`"}}};
    const std::string script = fivrs::batch::SlurmExecutor::taskScript(jobs, {0}, state, "/bin/echo");
    QFile f(path("quoting/t.sh"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(script.c_str());
    f.close();
    const auto r = fivrs::batch::runCommand({"env", "SLURM_ARRAY_TASK_ID=0", "bash", path("quoting/t.sh").toStdString()});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(bytes(QString::fromStdString(state.outPath(0))), std::string("convert a b it's $HOME `x`\n"));
    QCOMPARE(state.exitCode(0), std::optional<int>(0));
    QVERIFY(fivrs::batch::runCommand({"env", "SLURM_ARRAY_TASK_ID=7", "bash", path("quoting/t.sh").toStdString()}).exitCode != 0);
  }

  void localExecutorRunsFailsAndResumes() {
    runAndResume("local", {"--workers", "2"}, &localFolder_);
    QVERIFY(!localFolder_.isEmpty());
    const nlohmann::json metrics = nlohmann::json::parse(bytes(localFolder_ + "/job_1.out"));
    QVERIFY(metrics["removed_volume_mm3"].get<double>() > 1.0);
    QCOMPARE(bytes(localFolder_ + "/job_2.out"), bytes(localFolder_ + "/job_1.out"));  // the same recording
    QVERIFY(QFile::exists(path("local/out dir/it's.seg.nrrd")));
  }

  void slurmExecutorGivesTheSameResults() {
    const QString why = fivrs::test::SlurmCluster::whyNot();
    if (!why.isEmpty()) QSKIP(qPrintable("no Slurm here: " + why));
    QVERIFY2(!localFolder_.isEmpty(), "the local run comes first");
    fivrs::test::SlurmCluster cluster;
    QString error;
    QVERIFY2(cluster.start(&error), qPrintable(error));
    QString folder;
    runAndResume("slurm", {"--executor", "slurm", "--partition", "debug"}, &folder);
    QVERIFY(!folder.isEmpty());
    for (int job = 0; job < 3; ++job) {
      const QString name = QString("/job_%1.out").arg(job);
      QCOMPARE(bytes(folder + name), bytes(localFolder_ + name));
    }
    QCOMPARE(bytes(path("slurm/out dir/it's.seg.nrrd")), bytes(path("local/out dir/it's.seg.nrrd")));
    // The tasks' Slurm logs are kept beside the script.
    QVERIFY(QFile::exists(folder + "/slurm/tasks.sh"));
    QVERIFY(!QDir(folder + "/slurm").entryList({"task_*.log"}, QDir::Files).isEmpty());
  }
};

QTEST_GUILESS_MAIN(TestBatch)
#include "test_batch.moc"
