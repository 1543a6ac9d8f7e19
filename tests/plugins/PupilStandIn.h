#pragma once
// Runs tests/plugins/pupil_standin.py (a stand-in Pupil Capture) as a child process and reads
// what it says: "ready <port> <pub port>", then "cmd <command> [mono <s>]" per command received,
// "notify ..." per notification and "calibration ok|error ..." (its check of a calibration).
#include <netinet/in.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <QProcess>
#include <QStringList>
#include <QtTest>

namespace fivrs::pupiltest {

// CLOCK_MONOTONIC in seconds: Python's time.monotonic() reads the same clock.
inline double monotonicSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// A TCP port nobody listens on right now.
inline int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 0;
  if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  if (fd >= 0) ::close(fd);
  return port;
}

class PupilStandIn {
 public:
  explicit PupilStandIn(int port, QStringList extra = {}) : port_(port), extra_(std::move(extra)) {}
  ~PupilStandIn() { kill(); }

  // Starts it and waits for its "ready" line; false (with the reason in *error) otherwise.
  bool start(QString* error) {
    lines_.clear();
    buffer_.clear();
    process_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process_.start(QStringLiteral("/usr/bin/python3"),
                   QStringList{QStringLiteral(FIVRS_PUPIL_STANDIN), "--port", QString::number(port_)} + extra_);
    if (!process_.waitForStarted(10000)) return *error = process_.errorString(), false;
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < 15000) {
      read();
      for (const QString& l : lines_)
        if (l.startsWith(QLatin1String("ready "))) {
          pubPort_ = l.section(' ', 2, 2).toInt();
          return true;
        }
      if (process_.state() != QProcess::Running) break;
      process_.waitForReadyRead(100);
    }
    *error = QStringLiteral("pupil_standin.py did not get ready (exit %1)").arg(process_.exitCode());
    return false;
  }

  // SIGKILL: gone at once, as a crashed Pupil Capture.
  void kill() {
    if (process_.state() == QProcess::NotRunning) return;
    process_.kill();
    process_.waitForFinished(5000);
  }

  // The commands received so far ("SUB_PORT", "T 12.5 mono 1234.5", "t", "R name", "r").
  QStringList commands() {
    read();
    QStringList out;
    for (const QString& l : lines_)
      if (l.startsWith(QLatin1String("cmd "))) out.append(l.mid(4));
    return out;
  }
  // Its other lines that start with `prefix` ("notify ", "calibration "), prefix removed.
  QStringList lines(const QString& prefix) {
    read();
    QStringList out;
    for (const QString& l : lines_)
      if (l.startsWith(prefix)) out.append(l.mid(prefix.size()));
    return out;
  }
  bool saw(const QString& prefix) {
    for (const QString& c : commands())
      if (c == prefix || c.startsWith(prefix + ' ')) return true;
    return false;
  }
  int pubPort() const { return pubPort_; }

 private:
  void read() {
    buffer_ += QString::fromUtf8(process_.readAllStandardOutput());
    int nl;
    while ((nl = buffer_.indexOf('\n')) >= 0) {
      lines_.append(buffer_.left(nl));
      buffer_.remove(0, nl + 1);
    }
  }

  int port_;
  QStringList extra_;
  QProcess process_;
  QString buffer_;
  QStringList lines_;
  int pubPort_ = 0;
};

}  // namespace fivrs::pupiltest
