#include "SessionOutput.h"

#include <QCloseEvent>
#include <QGuiApplication>
#include <QScreen>
#include <QVBoxLayout>
#include <QWidget>
#include <QWindow>

#include "widgets/View3DWidget.h"

namespace fivrs::session {

namespace {

QScreen* chooseScreen(int index, QString* error) {
  const QList<QScreen*> screens = QGuiApplication::screens();
  if (index < 0) return QGuiApplication::primaryScreen();
  if (index >= screens.size()) {
    if (error)
      *error = QString("--screen %1: this display has %2 screen(s), numbered from 0; plug the headset in and "
                       "pick its screen in the Session dock").arg(index).arg(screens.size());
    return nullptr;
  }
  return screens[index];
}

}  // namespace

std::unique_ptr<SessionOutput> SessionOutput::open(const SessionOptions& options, QString* error) {
  QScreen* screen = chooseScreen(options.screen, error);
  if (!screen) return nullptr;
  std::unique_ptr<SessionOutput> out(new SessionOutput);
  out->window_ = std::make_unique<QWidget>();
  out->window_->setWindowTitle(QString("FIVRS session - %1").arg(options.participant));
  auto* layout = new QVBoxLayout(out->window_.get());
  layout->setContentsMargins(0, 0, 0, 0);
  out->view_ = new View3DWidget(out->window_.get());
  out->view_->setRememberSettings(false);
  layout->addWidget(out->view_);
  out->window_->installEventFilter(out.get());
  const QRect area = screen->availableGeometry();
  if (options.output == Output::Window) {
    const QSize size = QSize(1280, 800).boundedTo(area.size());
    out->window_->resize(size);
    out->window_->move(area.center() - QPoint(size.width() / 2, size.height() / 2));
    out->window_->show();
    return out;
  }
  if (!out->openHmd(options, screen, error)) return nullptr;
  return out;
}

bool SessionOutput::openHmd(const SessionOptions&, QScreen*, QString* error) {
  if (error) *error = "HMD output: not built yet";
  return false;
}

SessionOutput::~SessionOutput() {
  if (window_) window_->removeEventFilter(this);
}

QImage SessionOutput::grabFrame() { return view_->grabRendered(); }

bool SessionOutput::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_.get() && event->type() == QEvent::Close) emit closed();
  return QObject::eventFilter(watched, event);
}

}  // namespace fivrs::session
