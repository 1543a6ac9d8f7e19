// fivrs: the workstation. `fivrs [PATH...] [--screenshot FILE.png]` (INTERFACES.md).
#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QTimer>
#include <cstdio>
#include <iostream>

#include "MainWindow.h"
#include "widgets/View3DWidget.h"
#include "widgets/VtkBridgeWidget.h"

namespace {

constexpr const char* kDemo = "demo:temporal-bone";

int fail(const QString& message) {
  std::cerr << "error: " << message.toStdString() << "\n";
  return 2;
}

// Waits for the first 3D frame (or a timeout), then saves the whole window.
int takeScreenshotAndQuit(QApplication& app, fivrs::MainWindow& window, const QString& file) {
  bool framed = false;
  QObject::connect(window.view3D(), &fivrs::View3DWidget::frameRendered, &window, [&] { framed = true; });
  QTimer timeout;
  timeout.setSingleShot(true);
  timeout.start(60000);
  while (!framed && timeout.isActive()) app.processEvents(QEventLoop::WaitForMoreEvents, 50);
  // Let the slice views and panels paint once more after the 3D frame.
  for (int i = 0; i < 5; ++i) app.processEvents();
  if (!framed) std::cerr << "warning: no 3D frame within 60 s; saving the window as it is\n";
  if (!window.grab().save(file)) return fail(QString("cannot write screenshot '%1': check the folder exists and is writable").arg(file));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The surface format must be set before the application object (STACK.md).
  fivrs::VtkBridgeWidget::installDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FIVRS");
  QApplication::setApplicationName("Workstation");
  QApplication::setApplicationVersion(FIVRS_VERSION);

  QCommandLineParser cli;
  cli.setApplicationDescription("FIVRS Workstation: review and drill skull-base anatomy.");
  cli.addHelpOption();
  cli.addVersionOption();
  cli.addPositionalArgument("PATH", "Scans or segmentations to open (default: demo:temporal-bone).", "[PATH...]");
  const QCommandLineOption screenshot("screenshot", "Load, render once, save the window to FILE.png and exit.", "FILE.png");
  cli.addOption(screenshot);
  if (!cli.parse(app.arguments())) return fail(cli.errorText() + "; see fivrs --help");
  if (cli.isSet("help")) cli.showHelp(0);
  if (cli.isSet("version")) cli.showVersion();

  fivrs::MainWindow window;
  window.restoreLayoutSettings();
  const bool batch = cli.isSet(screenshot);
  window.show();

  QStringList paths = cli.positionalArguments();
  if (paths.isEmpty()) paths << kDemo;
  for (const QString& path : paths) {
    QString error;
    if (window.openPath(path, &error)) continue;
    if (batch) return fail(error);
    QMessageBox::warning(&window, QObject::tr("Open"), error);
  }
  // Benchmarks time the process start to the first 3D frame of the loaded data through this
  // line on stdout (connected after loading: the empty view before it does not count).
  if (qEnvironmentVariableIsSet("FIVRS_REPORT_FIRST_FRAME")) {
    auto* once = new QMetaObject::Connection;
    *once = QObject::connect(window.view3D(), &fivrs::View3DWidget::frameRendered, &window, [once] {
      std::cout << "fivrs: first 3D frame" << std::endl;
      QObject::disconnect(*once);
      delete once;
    });
  }
  if (batch) return takeScreenshotAndQuit(app, window, cli.value(screenshot));
  return app.exec();
}
