#include "JoystickPedal.h"

#include <fcntl.h>
#include <linux/joystick.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace fivrs::devices {
namespace {

constexpr uint32_t kPedalCapabilities = kPedal | kClutch;
// Enough for a burst of events without letting a flooding device starve the GUI thread.
constexpr int kMaxEventsPerPoll = 256;

QString errnoText(int e) { return QString::fromLocal8Bit(std::strerror(e)); }

}  // namespace

double joystickAxisToPedal(int raw, const JoystickCalibration& c) {
  // (raw - rest) / (press - rest) works for both directions: an inverted axis has press < rest.
  const double lo = c.rawReleased, hi = c.rawPressed;
  if (hi == lo) return 0.0;
  return std::clamp((raw - lo) / (hi - lo), 0.0, 1.0);
}

JoystickPedal::JoystickPedal(const QString& path, const JoystickMapping& mapping, QObject* parent)
    : InputDevice(QStringLiteral("js:") + path, tr("Foot pedal (%1)").arg(path), DeviceKind::FootPedal,
                  kPedalCapabilities, parent),
      path_(path), mapping_(mapping) {
  openPath();
}

JoystickPedal::JoystickPedal(int fd, const QString& name, const JoystickMapping& mapping, QObject* parent)
    : InputDevice(QStringLiteral("js-fd:") + name, name, DeviceKind::FootPedal, kPedalCapabilities, parent),
      mapping_(mapping), fd_(fd) {
  if (fd_ < 0) {
    setConnection(ConnectionState::Error, tr("no file descriptor"));
    return;
  }
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
  setConnection(ConnectionState::Connected);
}

JoystickPedal::~JoystickPedal() { closeFd(); }

void JoystickPedal::setMapping(const JoystickMapping& mapping) {
  if (mapping.speedAxis != mapping_.speedAxis || !(mapping.calibration == mapping_.calibration)) restSeen_ = false;
  mapping_ = mapping;
  updatePedal();
}

void JoystickPedal::setIdentity(const JoystickIdentity& identity) {
  identity_ = identity;
  if (driverName_.isEmpty() && !identity.name.isEmpty() && !path_.isEmpty())
    setDisplayName(tr("%1 (%2)").arg(identity.name, path_));
}

int JoystickPedal::rawAxis(int axis) const {
  return axis >= 0 && axis < kMaxAxes ? axes_[static_cast<std::size_t>(axis)] : 0;
}

bool JoystickPedal::axisSeen(int axis) const {
  return axis >= 0 && axis < kMaxAxes && axesSeen_[static_cast<std::size_t>(axis)];
}

bool JoystickPedal::openPath() {
  closeFd();
  if (path_.isEmpty()) return false;
  fd_ = ::open(path_.toLocal8Bit().constData(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    setConnection(ConnectionState::Error,
                  e == EACCES ? tr("permission denied (add the user to the 'input' group)") : errnoText(e));
    return false;
  }
  char name[128] = {};
  // Only a real joystick node answers; a FIFO keeps the path as its name.
  if (::ioctl(fd_, JSIOCGNAME(sizeof(name) - 1), name) > 0 && name[0]) {
    driverName_ = QString::fromLocal8Bit(name).trimmed();
    setDisplayName(tr("%1 (%2)").arg(driverName_, path_));
  }
  axes_.fill(0);
  axesSeen_.fill(false);
  axisCount_ = 0;
  restSeen_ = false;
  switchDown_ = false;
  pending_.clear();
  setConnection(ConnectionState::Connected);
  return true;
}

void JoystickPedal::closeFd() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  pending_.clear();
}

void JoystickPedal::markDisconnected(const QString& reason) {
  closeFd();
  setConnection(ConnectionState::Disconnected, reason);
}

bool JoystickPedal::reconnect(const QString& path) {
  if (isConnected()) return true;
  if (!path.isEmpty()) path_ = path;
  return openPath();
}

void JoystickPedal::poll() {
  if (fd_ < 0) return;
  for (int n = 0; n < kMaxEventsPerPoll; ++n) {
    js_event ev;
    const std::size_t have = static_cast<std::size_t>(pending_.size());
    char* dst = reinterpret_cast<char*>(&ev);
    std::memcpy(dst, pending_.constData(), have);
    const ssize_t got = ::read(fd_, dst + have, sizeof(ev) - have);
    if (got > 0) {
      if (have + static_cast<std::size_t>(got) < sizeof(ev)) {
        pending_ = QByteArray(dst, static_cast<qsizetype>(have + static_cast<std::size_t>(got)));
        continue;
      }
      pending_.clear();
      handleEvent(ev.type, ev.number, ev.value);
      continue;
    }
    if (got == 0) {  // the writer end closed (FIFO/socket); a real node never reads 0
      markDisconnected(tr("unplugged"));
      return;
    }
    const int e = errno;
    if (e == EINTR) continue;
    if (e == EAGAIN || e == EWOULDBLOCK) break;
    if (e == ENODEV || e == EIO || e == ENXIO || e == EBADF) markDisconnected(tr("unplugged"));
    else {
      closeFd();
      setConnection(ConnectionState::Error, errnoText(e));
    }
    return;
  }
  // A hang-up with nothing left to read (some descriptors say so only through poll()).
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) && !(p.revents & POLLIN))
    markDisconnected(tr("unplugged"));
}

void JoystickPedal::handleEvent(uint8_t type, uint8_t number, int16_t value) {
  // JS_EVENT_INIT marks the state the driver reports on open: apply it as a level, but it is
  // not a press, so it never changes the burr.
  const bool init = (type & JS_EVENT_INIT) != 0;
  type = static_cast<uint8_t>(type & ~JS_EVENT_INIT);
  if (type == JS_EVENT_AXIS) {
    if (number >= kMaxAxes) return;
    axes_[number] = value;
    axesSeen_[number] = true;
    axisCount_ = std::max(axisCount_, number + 1);
    if (number == mapping_.speedAxis) updatePedal();
    return;
  }
  if (type != JS_EVENT_BUTTON) return;
  const bool down = value != 0;
  const int b = number;
  if (b == mapping_.switchButton) {
    switchDown_ = down;
    updatePedal();
  }
  if (b == mapping_.clutchButton) mutableInput().clutch = down;
  if (down && !init) {
    if (b == mapping_.burrNextButton) requestAction(DeviceAction::BurrNext);
    if (b == mapping_.burrPreviousButton) requestAction(DeviceAction::BurrPrevious);
  }
}

void JoystickPedal::updatePedal() {
  if (!isConnected()) return;
  // Until the axis has reported, and been seen at rest, the pedal reads released: never guess
  // "pressed", and never take an axis resting mid-way (a centred stick) for a pressed pedal.
  double axis = 0.0;
  if (axisSeen(mapping_.speedAxis)) {
    const double depth = joystickAxisToPedal(rawAxis(), mapping_.calibration);
    if (depth <= kRestTolerance) restSeen_ = true;
    if (restSeen_) axis = depth;
  }
  mutableInput().pedal = std::max(axis, switchDown_ ? 1.0 : 0.0);
}

QString JoystickPedal::notArmedReason() const {
  if (!isConnected() || mapping_.speedAxis < 0 || restSeen_) return {};
  if (!axisSeen(mapping_.speedAxis))
    return tr("axis %1 has not reported yet; it counts once it is seen at rest").arg(mapping_.speedAxis);
  const int depth = qRound(joystickAxisToPedal(rawAxis(), mapping_.calibration) * 100);
  return tr("axis %1 reads %2 % and has not been seen at rest: release the pedal; if it is released, "
            "calibrate it in the Devices dock (a centred stick or an inverted axis never arms)")
      .arg(mapping_.speedAxis)
      .arg(depth);
}

QString JoystickPedal::detail() const {
  if (const QString why = notArmedReason(); !why.isEmpty()) return tr("not armed: %1").arg(why);
  QString s = tr("pedal %1 %").arg(qRound(input().pedal * 100));
  if (input().clutch) s += tr(", clutch");
  if (!path_.isEmpty()) s += QStringLiteral(", ") + path_;
  return s;
}

}  // namespace fivrs::devices
