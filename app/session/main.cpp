// fivrs-session: the immersive drilling session as its own process (INTERFACES.md), launched
// and supervised by the workstation's Session dock or run by hand.
#include <QApplication>
#include <QSocketNotifier>
#include <csignal>
#include <iostream>
#include <unistd.h>

#include "ImmersiveSession.h"
#include "SessionOptions.h"
#include "widgets/VtkBridgeWidget.h"

namespace {

int signalPipe[2] = {-1, -1};

// SIGTERM / SIGINT end the session the normal way (the recording is closed cleanly): the handler
// only writes a byte, the event loop does the rest.
void onSignal(int) {
  const char c = 1;
  [[maybe_unused]] const ssize_t n = ::write(signalPipe[1], &c, 1);
}

}  // namespace

int main(int argc, char** argv) {
  fivrs::VtkBridgeWidget::installDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("FIVRS");
  QApplication::setApplicationName("Session");
  QApplication::setApplicationVersion(FIVRS_VERSION);

  QString error, help;
  const std::optional<fivrs::session::SessionOptions> options =
      fivrs::session::parseSessionOptions(app.arguments().mid(1), &error, &help);
  if (!options) {
    if (!help.isEmpty()) { std::cout << help.toStdString(); return 0; }
    std::cerr << "error: " << error.toStdString() << "\n";
    return 2;
  }

  fivrs::session::ImmersiveSession session(*options);
  int exitCode = 0;
  QObject::connect(&session, &fivrs::session::ImmersiveSession::finished, &app, [&](int code) {
    exitCode = code;
    app.quit();
  });
  if (::pipe(signalPipe) == 0) {
    auto* notifier = new QSocketNotifier(signalPipe[0], QSocketNotifier::Read, &app);
    QObject::connect(notifier, &QSocketNotifier::activated, &session, [&session] { session.finish(0); });
    std::signal(SIGTERM, onSignal);
    std::signal(SIGINT, onSignal);
  }
  if (!session.start(&error)) {
    std::cerr << "error: " << error.toStdString() << "\n";
    session.finish(2);
    return 2;
  }
  app.exec();
  return exitCode;
}
