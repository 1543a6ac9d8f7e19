// The instructor's controls on a real fivrs-session under supervision (Xvfb): the Session dock's
// mirror shows what the session renders (frames through shared memory), a message reaches the
// trainee's HUD, drilling pauses and resumes, the mirror stops when turned off.
#include <QCheckBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "app/InstructorPanel.h"
#include "app/SessionSupervisor.h"
#include "support/GuiTestMain.h"

using fivrs::InstructorPanel;
using fivrs::SessionSupervisor;
using State = SessionSupervisor::State;

namespace {
bool waitFor(const std::function<bool()>& done, int ms) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < ms) QTest::qWait(20);
  return done();
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
  return int(colours.size());
}
}  // namespace

class TestSessionInstructor : public QObject {
  Q_OBJECT
 private slots:
  void mirrorMessageAndPause() {
    QVERIFY2(QFileInfo(FIVRS_SESSION_BIN).isExecutable(), FIVRS_SESSION_BIN);
    SessionSupervisor s;
    s.setExecutable(FIVRS_SESSION_BIN);
    InstructorPanel panel(&s);
    panel.resize(400, 400);
    panel.show();
    QSignalSpy frames(&s, &SessionSupervisor::mirrorFrame);
    QStringList said;  // the session's replies and log, for a failure's message
    connect(&s, &SessionSupervisor::commandReplied, this, [&](int, bool ok, const QString& m) { said << (ok ? "ok: " : "refused: ") + m; });
    connect(&s, &SessionSupervisor::logged, this, [&](const QString& m) { said << m; });
    fivrs::session::SessionOptions o;
    o.anatomy = "demo:temporal-bone";
    QString error;
    QVERIFY2(s.start(o, &error), qPrintable(error));
    QVERIFY2(waitFor([&] { return s.state() == State::Running; }, 60000), qPrintable(SessionSupervisor::stateText(s.state())));

    // The mirror starts by itself: frames of the session's view, the anatomy in them.
    QVERIFY2(waitFor([&] { return frames.count() >= 3; }, 30000), qPrintable(said.join("\n")));
    const QImage frame = frames.last()[0].value<QImage>();
    QVERIFY(!frame.isNull());
    if (qEnvironmentVariableIsSet("FIVRS_SAVE_MIRROR")) frame.save(qEnvironmentVariable("FIVRS_SAVE_MIRROR"));  // to look at
    QVERIFY(frame.width() <= 640 && frame.width() >= 64);
    QVERIFY2(distinctColours(frame) > 50, qPrintable(QString::number(distinctColours(frame))));
    QVERIFY(frames.last()[1].toLongLong() > frames.first()[1].toLongLong());
    QVERIFY(panel.framesShown() >= 3);
    // The delay from the session's copy to here: reported, not judged (a timing of this machine).
    qInfo("mirror delay of the last frame: %lld ms", frames.last()[2].toLongLong());
    QVERIFY(frames.last()[2].toLongLong() >= 0);
    QVERIFY(!panel.mirrorView()->pixmap().isNull());

    // Heartbeats (and so the status) wait while the session renders a frame on a loaded CPU:
    // generous timeouts below.
    // A message for the trainee's HUD.
    panel.messageEdit()->setText("Thin the bone over the sinus");
    QTest::mouseClick(panel.sendButton(), Qt::LeftButton);
    QVERIFY(waitFor([&] { return s.status().instructorMessage == "Thin the bone over the sinus"; }, 20000));
    QVERIFY(panel.messageEdit()->text().isEmpty());

    // Pause and resume drilling.
    QTest::mouseClick(panel.pauseButton(), Qt::LeftButton);
    QVERIFY(waitFor([&] { return s.status().paused; }, 20000));
    QVERIFY(!s.status().drillOn);
    QCOMPARE(panel.pauseButton()->text(), QString("Resume drilling"));
    QTest::mouseClick(panel.pauseButton(), Qt::LeftButton);
    QVERIFY(waitFor([&] { return !s.status().paused; }, 20000));

    // Off: the session stops writing frames.
    QVERIFY(s.status().mirrorOn);
    panel.mirrorToggle()->setChecked(false);
    QVERIFY(waitFor([&] { return !s.status().mirrorOn; }, 20000));
    const qint64 shown = panel.framesShown();
    QTest::qWait(600);
    QCOMPARE(panel.framesShown(), shown);

    s.stop();
    QVERIFY(waitFor([&] { return s.state() == State::Ended; }, 15000));
  }

  void inAHeadsetTheMirrorIsTheLeftEyeBeforeTheLensWarp() {
    SessionSupervisor s;
    s.setExecutable(FIVRS_SESSION_BIN);
    InstructorPanel panel(&s);
    QSignalSpy frames(&s, &SessionSupervisor::mirrorFrame);
    fivrs::session::SessionOptions o;
    o.anatomy = "demo:temporal-bone";
    o.output = fivrs::session::Output::Hmd;
    QString error;
    QVERIFY2(s.start(o, &error), qPrintable(error));
    QVERIFY(waitFor([&] { return frames.count() >= 2; }, 60000));
    const QImage eye = frames.last()[0].value<QImage>();
    // One eye at the Vive Pro panel's aspect (1440x1600: taller than wide), not the side-by-side
    // frame (twice as wide as tall); unwarped, so its corners show the view, not the black of the
    // lens mask.
    QVERIFY2(eye.height() > eye.width(), qPrintable(QString("%1x%2").arg(eye.width()).arg(eye.height())));
    QVERIFY(qGray(eye.pixel(1, 1)) > 10);
    if (qEnvironmentVariableIsSet("FIVRS_SAVE_MIRROR")) eye.save(qEnvironmentVariable("FIVRS_SAVE_MIRROR") + ".hmd.png");
    s.stop();  // a headset frame takes seconds on llvmpipe: the session may be killed after the grace time
    QVERIFY(waitFor([&] { return !s.running(); }, 30000));
  }
};

FIVRS_GUI_TEST_MAIN(TestSessionInstructor)
#include "test_session_instructor.moc"
