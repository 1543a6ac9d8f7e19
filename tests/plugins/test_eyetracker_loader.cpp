// The eye-tracker plugin loader: only <executable>/../plugins, the Pupil plugin found there by
// its metadata, and errors that say what, which file and what to do (no such folder, unknown
// scheme, a file that is not a plugin, a plugin that cannot be loaded, a URL the plugin rejects).
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include "plugins/EyeTrackerLoader.h"

using namespace fivrs::eyetracking;

class TestEyeTrackerLoader : public QObject {
  Q_OBJECT
 private slots:
  void theApplicationsOwnPluginFolder() {
    // build/tests/<this test> -> build/plugins, where CMake puts the plugins.
    QCOMPARE(applicationPluginFolder(), QDir::cleanPath(QStringLiteral(FIVRS_PLUGIN_DIR)));
    const auto plugins = listEyeTrackerPlugins(applicationPluginFolder());
    bool pupil = false;
    for (const EyeTrackerPluginInfo& p : plugins)
      if (p.problem.isEmpty() && p.schemes.contains("pupil")) pupil = true;
    QVERIFY(pupil);
  }

  void createsAPupilTracker() {
    QString error;
    auto t = createEyeTracker("pupil://127.0.0.1:50123", &error);
    QVERIFY2(t, qPrintable(error));
    QCOMPARE(QString::fromStdString(t->describe()), QString("Pupil Capture at tcp://127.0.0.1:50123"));
    QCOMPARE(t->status().state, TrackerState::Stopped);
    // The default port is Pupil Remote's; the scheme is case-insensitive.
    t = createEyeTracker("PUPIL://localhost", &error);
    QVERIFY2(t, qPrintable(error));
    QCOMPARE(QString::fromStdString(t->describe()), QString("Pupil Capture at tcp://localhost:50020"));
  }

  void badUrlsSayWhatIsWrong() {
    QString error;
    QVERIFY(!createEyeTracker("not a url", &error));
    QVERIFY2(error.contains("is not a URL") && error.contains("pupil://"), qPrintable(error));
    QVERIFY(!createEyeTracker("tobii://127.0.0.1:1", &error));
    QVERIFY2(error.contains("unknown eye-tracker scheme 'tobii'") && error.contains("pupil://") &&
                 error.contains(applicationPluginFolder()),
             qPrintable(error));
    QVERIFY(!createEyeTracker("pupil://127.0.0.1:50020/some/path", &error));
    QVERIFY2(error.contains("without a path"), qPrintable(error));
    QVERIFY(!createEyeTracker("pupil://127.0.0.1:50020?speed=3", &error));
    QVERIFY2(error.contains("unknown option 'speed'") && error.contains("timeout_ms"), qPrintable(error));
    QVERIFY(!createEyeTracker("pupil://127.0.0.1:50020?timeout_ms=-1", &error));
    QVERIFY2(error.contains("timeout_ms=-1 is not a positive number"), qPrintable(error));
  }

  void noPluginFolder() {
    QString error;
    QVERIFY(!createEyeTracker("pupil://127.0.0.1", "/nonexistent/fivrs/plugins", &error));
    QVERIFY2(error.contains("no plugin folder /nonexistent/fivrs/plugins") && error.contains("reinstall"), qPrintable(error));
  }

  void unusablePluginsAreNamed() {
    QTemporaryDir dir;
    // A plugin whose metadata is fine but which the dynamic linker refuses, and a file that is
    // no plugin at all.
    QVERIFY(QFile::copy(FIVRS_BROKEN_PLUGIN, dir.filePath("libbroken.so")));
    QFile garbage(dir.filePath("libgarbage.so"));
    QVERIFY(garbage.open(QIODevice::WriteOnly));
    garbage.write("this is not an ELF file");
    garbage.close();
    QString error;
    QVERIFY(!createEyeTracker("broken://x", dir.path(), &error));
    QVERIFY2(error.contains(dir.filePath("libbroken.so")) && error.contains("failed to load") &&
                 error.contains("fivrs_test_symbol_that_no_library_defines"),
             qPrintable(error));
    QVERIFY(!createEyeTracker("pupil://127.0.0.1", dir.path(), &error));
    QVERIFY2(error.contains("unknown eye-tracker scheme 'pupil'") && error.contains("broken://") &&
                 error.contains("libgarbage.so: not a Qt plugin"),
             qPrintable(error));
  }
};

QTEST_GUILESS_MAIN(TestEyeTrackerLoader)
#include "test_eyetracker_loader.moc"
