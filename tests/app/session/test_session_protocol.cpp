// The supervision protocol (framing, messages, a round trip over a real local socket), the
// session's command line, and the HUD's text: no window needed.
#include <QCoreApplication>
#include <QLocalServer>
#include <QLocalSocket>
#include <QSignalSpy>
#include <QtTest>

#include "app/session/ControlChannel.h"
#include "app/session/ControlProtocol.h"
#include "app/session/SessionHud.h"
#include "app/session/SessionOptions.h"

using namespace fivrs::session;

class TestSessionProtocol : public QObject {
  Q_OBJECT
 private slots:
  void decodesMessagesSplitAnywhere() {
    const QByteArray stream = encodeMessage(helloMessage(42, "0.1.0")) + encodeMessage(commandMessage(7, command::kBurr, {{"burr_mm", 2.0}}));
    // Byte by byte: a message appears only once its line is complete.
    MessageDecoder d;
    QList<QJsonObject> got;
    for (char c : stream) {
      d.append(QByteArray(1, c));
      while (auto m = d.next()) got << *m;
    }
    QCOMPARE(got.size(), 2);
    QCOMPARE(got[0].value("type").toString(), QString("hello"));
    QCOMPARE(got[0].value("protocol").toInt(), kProtocolVersion);
    QCOMPARE(got[0].value("pid").toInt(), 42);
    QCOMPARE(got[1].value("command").toString(), QString(command::kBurr));
    QCOMPARE(got[1].value("id").toInt(), 7);
    QCOMPARE(got[1].value("burr_mm").toDouble(), 2.0);
    QVERIFY(d.error().isEmpty());
  }

  void refusesWhatIsNotTheProtocol() {
    MessageDecoder notJson;
    notJson.append("GET / HTTP/1.1\n");
    QVERIFY(!notJson.next());
    QVERIFY(notJson.error().contains("not a JSON object"));
    MessageDecoder noType;
    noType.append("{\"id\": 1}\n");
    QVERIFY(!noType.next());
    QVERIFY(noType.error().contains("type"));
    MessageDecoder endless;
    endless.append(QByteArray(kMaxLineBytes + 10, 'x'));
    QVERIFY(!endless.next());
    QVERIFY(endless.error().contains("1 MB"));
  }

  void roundTripsOverALocalSocket() {
    QLocalServer server;
    const QString name = QString("fivrs-test-protocol-%1").arg(QCoreApplication::applicationPid());
    QLocalServer::removeServer(name);
    QVERIFY(server.listen(name));
    auto* clientSocket = new QLocalSocket;
    clientSocket->connectToServer(name);
    QVERIFY(clientSocket->waitForConnected(2000));
    QVERIFY(server.waitForNewConnection(2000));
    ControlChannel workstation(server.nextPendingConnection());
    ControlChannel session(clientSocket);
    QSignalSpy atWorkstation(&workstation, &ControlChannel::messageReceived);
    QSignalSpy atSession(&session, &ControlChannel::messageReceived);
    session.send(helloMessage(1, "x"));
    QVERIFY(atWorkstation.wait(2000));
    workstation.send(welcomeMessage());
    workstation.send(commandMessage(3, command::kStopRecording));
    QTRY_COMPARE_WITH_TIMEOUT(atSession.count(), 2, 2000);
    QCOMPARE(atSession[0][0].toJsonObject().value("type").toString(), QString("welcome"));
    QCOMPARE(atSession[1][0].toJsonObject().value("command").toString(), QString(command::kStopRecording));
    session.send(replyMessage(3, true, "closed"));
    QVERIFY(atWorkstation.wait(2000));
    const QJsonObject reply = atWorkstation.last()[0].toJsonObject();
    QCOMPARE(reply.value("id").toInt(), 3);
    QVERIFY(reply.value("ok").toBool());
    // Garbage from the peer closes the channel with a reason.
    QSignalSpy protocolError(&workstation, &ControlChannel::protocolError);
    session.socket()->write("not json\n");
    session.socket()->flush();
    QVERIFY(protocolError.wait(2000));
  }

  void optionsRoundTripThroughTheCommandLine() {
    SessionOptions o;
    o.anatomy = "/data/ear 3.seg.nrrd";
    o.output = Output::Hmd;
    o.screen = 1;
    o.profilePath = "vive-pro";
    o.recordFolder = "/tmp/rec";
    o.participant = "p07";
    o.controlSocket = "/tmp/sock";
    o.eyeTracker = "pupil://127.0.0.1:50020";
    o.durationS = 12.5;
    o.burrSizesMm = {2.0, 6.0};
    o.burr = {6.0, fivrs::sim::BurrType::Diamond};
    o.camerasHz = 10;
    o.cameraCompression = fivrs::recording::CameraCompression::Deflate;
    QString error;
    const auto back = parseSessionOptions(o.toArguments(), &error);
    QVERIFY2(back, qPrintable(error));
    QCOMPARE(back->anatomy, o.anatomy);
    QVERIFY(back->output == Output::Hmd);
    QCOMPARE(back->screen, 1);
    QCOMPARE(back->recordFolder, o.recordFolder);
    QCOMPARE(back->participant, o.participant);
    QCOMPARE(back->controlSocket, o.controlSocket);
    QCOMPARE(back->eyeTracker, o.eyeTracker);
    QCOMPARE(back->durationS, 12.5);
    QCOMPARE(back->burrSizesMm, o.burrSizesMm);
    QVERIFY(back->burr == o.burr);
    QCOMPARE(back->camerasHz, 10.0);
    QVERIFY(back->cameraCompression == fivrs::recording::CameraCompression::Deflate);
  }

  void optionErrorsSayWhatToDo() {
    const QList<QPair<QStringList, QString>> cases = {
        {{}, "--anatomy PATH is required"},
        {{"--anatomy", "demo:temporal-bone", "--output", "vr"}, "window or hmd"},
        {{"--anatomy", "demo:temporal-bone", "--frames", "0"}, "positive count"},
        {{"--anatomy", "demo:temporal-bone", "--frames", "3", "--duration", "2"}, "not both"},
        {{"--anatomy", "demo:temporal-bone", "--burrs", "3"}, "1, 2, 4, 6"},
        {{"--anatomy", "demo:temporal-bone", "--burrs", "2", "--burr", "4"}, "not in --burrs"},
        {{"--anatomy", "demo:temporal-bone", "--eye-tracker", "localhost"}, "pupil://"},
        {{"--anatomy", "demo:temporal-bone", "--screen", "-1"}, "screen index"},
        {{"--anatomy", "demo:temporal-bone", "--cameras", "10"}, "--record DIR"},
        {{"--anatomy", "demo:temporal-bone", "--record", "/tmp/r", "--cameras", "500"}, "0 (off) to 60 Hz"},
        {{"--anatomy", "demo:temporal-bone", "--record", "/tmp/r", "--cameras", "10", "--camera-compression", "zip"},
         "lz4, deflate or none"},
    };
    for (const auto& [args, expected] : cases) {
      QString error;
      QVERIFY(!parseSessionOptions(args, &error));
      QVERIFY2(error.contains(expected), qPrintable(args.join(' ') + " -> " + error));
    }
    QString error;
    const auto ok = parseSessionOptions({"--anatomy", "demo:temporal-bone", "--frames", "20"}, &error);
    QVERIFY(ok);
    QVERIFY(ok->output == Output::Window);
    QCOMPARE(ok->frames, 20);
    QCOMPARE(ok->participant, QString("anonymous"));
    QVERIFY(ok->cameraCompression == fivrs::recording::kDefaultCameraCompression);
  }

  void hudShowsBurrRecordingAndWarnings() {
    HudState s;
    s.burr = "2 mm diamond";
    s.speed = 0.62;
    s.drillOn = true;
    HudText t = hudText(s);
    QVERIFY(t.topLeft.contains("2 mm diamond"));
    QVERIFY(t.topLeft.contains("speed 62 %"));
    QVERIFY(t.topLeft.contains("ON"));
    QVERIFY(t.topRight.isEmpty());
    QVERIFY(t.bottom.isEmpty());
    s.recording = true;
    s.recordingS = 75.4;
    s.warning = "Near facial nerve";
    t = hudText(s);
    QCOMPARE(t.topRight, QString("REC 1:15"));
    QCOMPARE(t.bottom, QString("WARNING: Near facial nerve"));
  }

  void hudShowsTheNearestStructureAndTheInstructor() {
    HudState s;
    HudText t = hudText(s);
    QVERIFY(t.distance.isEmpty());
    QVERIFY(t.instructor.isEmpty());
    s.nearest = "Facial_Nerve";
    s.nearestMm = 0.6;
    s.instructor = "Stop and irrigate";
    t = hudText(s);
    QCOMPARE(t.distance, QString("Facial_Nerve 0.6 mm"));
    QCOMPARE(t.instructor, QString("Instructor: Stop and irrigate"));
    // Inside the 1 mm margin red, far away green (render/CriticalDistanceRamp.h).
    QVERIFY(t.distanceRgb[0] > 0.9 && t.distanceRgb[1] < 0.3);
    s.nearestMm = 12.0;
    t = hudText(s);
    QVERIFY(t.distanceRgb[1] > 0.7 && t.distanceRgb[0] < 0.3);
    s.nearestMm = -0.2;
    QCOMPARE(hudText(s).distance, QString("Facial_Nerve inside"));
  }
};

QTEST_GUILESS_MAIN(TestSessionProtocol)
#include "test_session_protocol.moc"
