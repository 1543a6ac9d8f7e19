#include "SessionOutput.h"

#include <QCloseEvent>
#include <QGuiApplication>
#include <QScreen>
#include <QVBoxLayout>
#include <QWidget>
#include <QWindow>

#include <vtkCamera.h>
#include <vtkRenderer.h>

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

bool SessionOutput::openHmd(const SessionOptions& options, QScreen* screen, QString* error) {
  const QString source = options.profilePath.isEmpty() ? QStringLiteral("vive-pro") : options.profilePath;
  std::string why;
  if (!HeadsetProfile::load(source.toStdString(), &profile_, &why)) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  hmd_ = true;
  const QSize panel(2 * profile_.eyeWidth, profile_.eyeHeight);
  const QRect area = screen->geometry();
  window_->setWindowFlag(Qt::FramelessWindowHint);
  if (area.size() == panel) {
    // The headset's own screen (extended mode): exactly its panel.
    window_->setGeometry(area);
    window_->show();
    window_->windowHandle()->setScreen(screen);
    window_->showFullScreen();
  } else {
    // Another screen: a preview of the HMD frame at the panel's aspect, as large as fits.
    const QSize size = panel.scaled(area.size().boundedTo(panel), Qt::KeepAspectRatio);
    note_ = QString("screen '%1' is %2x%3, the headset panel %4x%5: showing the HMD frame as a %6x%7 preview "
                    "(pick the headset's screen in the Session dock for the real output)")
                .arg(screen->name()).arg(area.width()).arg(area.height()).arg(panel.width()).arg(panel.height())
                .arg(size.width()).arg(size.height());
    window_->resize(size);
    window_->move(area.topLeft());
    window_->show();
  }
  applyHeadset();
  hudScale_ = 1.2;
  hudInset_ = 0.25;  // inside the lens's sharp centre
  return true;
}

void SessionOutput::applyHeadset() {
  // A microscope, not a walk-around: the head camera keeps the desktop view's field of view (the
  // anatomy fills the eye as it fills the window), and the stereo base shrinks with the viewing
  // distance as a stereo microscope's does, so depth stays comfortable (the profile's IPD at
  // 400 mm, FIVRS's working distance scale). The lens model is the profile's.
  HeadsetProfile eyes = profile_;
  eyes.verticalFovDeg = 0.0;
  const double distance = view_->renderer()->GetActiveCamera()->GetDistance();
  eyes.ipdMm = profile_.ipdMm * std::min(1.0, distance / 400.0);
  view_->setHeadset(&eyes);
}

void SessionOutput::onCameraReset() {
  if (hmd_) applyHeadset();
}

SessionOutput::~SessionOutput() {
  if (window_) window_->removeEventFilter(this);
}

void SessionOutput::viewFrustum(double* verticalFovDeg, double* aspect) const {
  *verticalFovDeg = view_->renderer()->GetActiveCamera()->GetViewAngle();
  *aspect = hmd_ ? profile_.eyeAspect() : double(std::max(1, view_->width())) / double(std::max(1, view_->height()));
}

QImage SessionOutput::grabFrame() { return view_->grabRendered(); }

bool SessionOutput::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_.get() && event->type() == QEvent::Close) emit closed();
  return QObject::eventFilter(watched, event);
}

}  // namespace fivrs::session
