#pragma once
// A real Orthanc (Debian's `orthanc`) for the PACS tests: its own temporary configuration and
// database, DICOM and HTTP ports on loopback picked free, the workstation ("FIVRS" at
// 127.0.0.1:<ourPort>) among its modalities (../shared/STACK.md). Started by the test, stopped
// (or killed, to cut a transfer short) by it.
#include <QProcess>
#include <QStandardPaths>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <string>

#include "io/pacs/PacsTypes.h"

namespace fivrs::test {

// A port nobody listens on now (the kernel's pick; closed again before use).
inline uint16_t freePort() {
  QTcpServer s;
  s.listen(QHostAddress::LocalHost, 0);
  return s.serverPort();
}

class OrthancServer {
 public:
  static bool installed() { return !QStandardPaths::findExecutable("Orthanc").isEmpty(); }

  // The AE title Orthanc answers to, and the port our storage SCP must listen on for C-MOVE.
  explicit OrthancServer(std::string aeTitle = "TESTPACS") : aeTitle_(std::move(aeTitle)) {
    dicomPort_ = freePort();
    httpPort_ = freePort();
    ourPort_ = freePort();
  }
  ~OrthancServer() { stop(); }

  bool start() {
    if (!dir_.isValid()) return false;
    const QString db = dir_.filePath("db");
    const QString config = dir_.filePath("orthanc.json");
    QFile f(config);
    if (!f.open(QIODevice::WriteOnly)) return false;
    f.write(QString(R"({ "Name": "FIVRS-TEST", "StorageDirectory": "%1", "IndexDirectory": "%1",
        "HttpPort": %2, "DicomPort": %3, "DicomAet": "%4", "RemoteAccessAllowed": false,
        "AuthenticationEnabled": false, "DicomCheckCalledAet": true, "DicomAlwaysAllowEcho": true,
        "DicomAlwaysAllowStore": true, "DicomModalities": { "fivrs": ["FIVRS", "127.0.0.1", %5] },
        "Plugins": [] })")
                .arg(db)
                .arg(httpPort_)
                .arg(dicomPort_)
                .arg(QString::fromStdString(aeTitle_))
                .arg(ourPort_)
                .toUtf8());
    f.close();
    process_.setProcessChannelMode(QProcess::MergedChannels);
    process_.setStandardOutputFile(dir_.filePath("orthanc.log"));
    process_.start("Orthanc", {config});
    if (!process_.waitForStarted(5000)) return false;
    // Ready when its DICOM port accepts (about 2 s here).
    for (int i = 0; i < 100; ++i) {
      QTcpSocket probe;
      probe.connectToHost(QHostAddress::LocalHost, dicomPort_);
      if (probe.waitForConnected(100)) return true;
      if (process_.state() == QProcess::NotRunning) return false;
      QTest::qWait(100);
    }
    return false;
  }

  void stop() {
    if (process_.state() == QProcess::NotRunning) return;
    process_.terminate();
    if (!process_.waitForFinished(5000)) {
      process_.kill();
      process_.waitForFinished(2000);
    }
  }
  // No goodbye: the association breaks off wherever it was. Only the signal, so any thread may
  // call it (a retrieval's progress callback); stop() reaps the process.
  void kill() {
    if (const qint64 pid = process_.processId(); pid > 0) ::kill(static_cast<pid_t>(pid), SIGKILL);
  }

  pacs::PacsServer server() const { return {aeTitle_, "127.0.0.1", dicomPort_}; }
  uint16_t ourPort() const { return ourPort_; }
  QString log() const {
    QFile f(dir_.filePath("orthanc.log"));
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()).right(2000) : QString();
  }

 private:
  std::string aeTitle_;
  uint16_t dicomPort_ = 0, httpPort_ = 0, ourPort_ = 0;
  QTemporaryDir dir_;
  QProcess process_;
};

}  // namespace fivrs::test
