#pragma once
// Helpers shared by the test_recording sources.
#include <QDir>
#include <QProcess>
#include <QtTest>
#include <QStringList>

#include <string>
#include <thread>

#include "RecordingTest.h"
#include "SyntheticSession.h"
#include "io/recording/SessionRecorder.h"

namespace fivrs::rectest {

inline sim::ChannelOptions recorderChannelOptions() {
  sim::ChannelOptions o;
  o.occupancy = false;
  return o;
}

inline QStringList h5Files(const QString& folder) {
  return QDir(folder).entryList({"*.h5"}, QDir::Files, QDir::Name);
}

// Records `session` as fast as the recorder drains (a producer thread, like the simulation's).
struct RecordResult {
  bool started = false;
  bool pushed = false;
  std::vector<std::string> files;
  recording::RecorderStats stats;
  std::string error;
  std::string sessionId;
};

inline RecordResult recordSession(const SyntheticSession& session, const recording::RecorderOptions& options,
                                  const recording::RecordingMetadata& meta = SyntheticSession::metadata()) {
  sim::SimulationChannel channel(recorderChannelOptions());
  recording::SessionRecorder recorder(options, meta, channel);
  RecordResult r;
  r.started = recorder.start();
  std::thread producer([&] { r.pushed = session.push(channel, false, 10.0); });
  producer.join();
  recorder.stop();
  r.files = recorder.files();
  r.stats = recorder.stats();
  r.error = recorder.lastError();
  r.sessionId = recorder.sessionId();
  return r;
}

// Starts `test_recording --child-realtime` and waits for its "started" line (simulation time 0).
inline void startRecordingChild(QProcess& child, const QString& folder, double seconds, double batch,
                                bool swmr = true) {
  QStringList args{"--child-realtime", folder, QString::number(seconds), QString::number(batch)};
  if (!swmr) args << "flush";
  child.start(QString::fromStdString(selfPath()), args);
  QVERIFY(child.waitForStarted(10000));
  QVERIFY(child.waitForReadyRead(20000));
  QCOMPARE(child.readLine().trimmed(), QByteArray("started"));
}

}  // namespace fivrs::rectest
