// fivrs-session's drill sound under supervision: the session runs without an audio device (as
// here under Xvfb) and says so; the Session dock's mute box mutes it through the protocol's
// mute command as the session starts and while it runs, and the heartbeat reports it.
#include <QCheckBox>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

#include "app/SessionDock.h"
#include "app/SessionSupervisor.h"
#include "app/session/ControlProtocol.h"
#include "model/Document.h"
#include "support/GuiTestMain.h"

using namespace fivrs;

namespace {
// The next reply about the sound after the first `seen` of them, within `ms` (the dock's other
// panels send commands of their own as the session starts).
bool nextSoundReply(QSignalSpy& replies, int* seen, int ms, bool* ok, QString* text) {
  QElapsedTimer t;
  t.start();
  for (;;) {
    int n = 0;
    for (const QList<QVariant>& r : replies)
      if (r[2].toString().startsWith("Drill sound") && n++ == *seen) {
        ++*seen;
        *ok = r[1].toBool();
        *text = r[2].toString();
        return true;
      }
    if (t.elapsed() > ms) return false;
    replies.wait(200);
  }
}
}  // namespace

class TestSessionSound : public QObject {
  Q_OBJECT
 private slots:
  void muteFromTheDockAndTheProtocol() {
    Document doc;
    SessionSupervisor supervisor;
    supervisor.setExecutable(FIVRS_SESSION_BIN);
    SessionDock dock(&doc, &supervisor);
    dock.muteSound()->setChecked(true);  // before the start: sent as soon as the session runs
    QSignalSpy replies(&supervisor, &SessionSupervisor::commandReplied);
    QStringList log;
    connect(&supervisor, &SessionSupervisor::logged, this, [&log](const QString& l) { log << l; });
    session::SessionOptions o;
    o.anatomy = "demo:temporal-bone";
    o.participant = "p12";
    QString error;
    QVERIFY2(supervisor.start(o, &error), qPrintable(error));
    bool ok = false;
    QString text;
    int seen = 0;
    QVERIFY2(nextSoundReply(replies, &seen, 60000, &ok, &text), qPrintable(log.join('\n')));
    QVERIFY(ok);
    QVERIFY2(text.startsWith("Drill sound muted."), qPrintable(text));
    // No audio device needed: the session says why it is silent and runs on.
    QTRY_VERIFY_WITH_TIMEOUT(log.join('\n').contains("No drill sound:") || log.join('\n').contains("Drill sound on "), 5000);
    dock.muteSound()->setChecked(false);
    QVERIFY(nextSoundReply(replies, &seen, 5000, &ok, &text));
    QVERIFY2(ok && text.startsWith("Drill sound on."), qPrintable(text));
    // The protocol directly: {"command": "mute", "on": true}.
    supervisor.sendCommand(session::command::kMute, {{"on", true}});
    QVERIFY(nextSoundReply(replies, &seen, 5000, &ok, &text));
    QVERIFY2(ok && text.startsWith("Drill sound muted."), qPrintable(text));
    QVERIFY(supervisor.running());
    supervisor.stop();
    QTRY_COMPARE_WITH_TIMEOUT(supervisor.state(), SessionSupervisor::State::Ended, 20000);
  }
};

FIVRS_GUI_TEST_MAIN(TestSessionSound)
#include "test_session_sound.moc"
