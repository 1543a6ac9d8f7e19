// startup_first_frame_s: from starting the workstation process to its first 3D frame of the demo.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>

#include "Benchmark.h"

namespace fivrs::bench {
namespace {

Figure startupFirstFrame() {
  Figure f{std::nullopt, "s", "lower", ""};
  if (qEnvironmentVariableIsEmpty("DISPLAY")) {
    f.note = "not measured: needs an X display (run under xvfb-run)";
    return f;
  }
  const QString exe = QCoreApplication::applicationDirPath() + "/fivrs";
  std::vector<double> runs;
  QString failure;
  for (int run = 0; run < 3; ++run) {
    QTemporaryDir home;  // fresh settings: the default layout, no recent files
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("FIVRS_REPORT_FIRST_FRAME", "1");
    env.insert("XDG_CONFIG_HOME", home.path());
    p.setProcessEnvironment(env);
    QElapsedTimer t;
    t.start();
    p.start(exe, {"--screenshot", home.path() + "/shot.png"});
    bool seen = false;
    while (!seen && p.state() != QProcess::NotRunning && t.elapsed() < 120000) {
      p.waitForReadyRead(100);
      while (p.canReadLine())
        if (p.readLine().startsWith("fivrs: first 3D frame")) seen = true;
    }
    const double s = t.elapsed() / 1000.0;
    if (!p.waitForFinished(30000)) p.kill();
    if (!seen) { failure = "no first-frame line from " + exe + ": " + QString::fromLocal8Bit(p.readAllStandardError()).right(200); break; }
    runs.push_back(s);
  }
  if (runs.empty()) { f.note = failure; return f; }
  f.value = median(runs);
  f.note = QString("median of %1 starts of build/bin/fivrs on demo:temporal-bone (200^3, 0.2 mm): process "
                   "start to the first rendered 3D frame, %2 platform").arg(runs.size()).arg(qgetenv("QT_QPA_PLATFORM").isEmpty() ? "default" : QString(qgetenv("QT_QPA_PLATFORM")));
  return f;
}

const Register reg("startup_first_frame_s", startupFirstFrame);

}  // namespace
}  // namespace fivrs::bench
