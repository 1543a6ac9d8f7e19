// runResponsively: the GUI thread's timers go on while the work runs on its own thread; the
// result and what the work throws come back to the caller.
#include <QApplication>
#include <QTimer>
#include <QtTest>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "app/RunResponsively.h"

using namespace fivrs;

class TestRunResponsively : public QObject {
  Q_OBJECT
 private slots:
  void timersRunWhileTheWorkRuns() {
    QWidget parent;
    int ticks = 0;
    QTimer timer;
    connect(&timer, &QTimer::timeout, [&] { ++ticks; });
    timer.start(10);
    const Qt::HANDLE gui = QThread::currentThreadId();
    Qt::HANDLE workThread = nullptr;
    const int value = runResponsively<int>(&parent, "working", std::function<int()>([&] {
      workThread = QThread::currentThreadId();
      std::this_thread::sleep_for(std::chrono::milliseconds(600));
      return 42;
    }));
    QCOMPARE(value, 42);
    QVERIFY(workThread != gui);
    // 600 ms at 10 ms: a blocked GUI thread would have ticked 0 times.
    QVERIFY2(ticks >= 10, qPrintable(QString("%1 timer ticks during the work").arg(ticks)));
  }

  void exceptionsComeBack() {
    bool caught = false;
    try {
      runResponsively(nullptr, "failing", [] { throw std::runtime_error("broken.h5: not an HDF5 file"); });
    } catch (const std::runtime_error& e) {
      caught = QString(e.what()).contains("broken.h5");
    }
    QVERIFY(caught);
  }
};

QTEST_MAIN(TestRunResponsively)
#include "test_run_responsively.moc"
