#include "RunResponsively.h"

#include <QEventLoop>
#include <QProgressDialog>
#include <QThread>

namespace fivrs {

void runResponsively(QWidget* dialogParent, const QString& label, const std::function<void()>& work) {
  std::exception_ptr failure;
  QThread* worker = QThread::create([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
  });
  QEventLoop loop;
  QObject::connect(worker, &QThread::finished, &loop, &QEventLoop::quit, Qt::QueuedConnection);
  QProgressDialog dialog(label, QString(), 0, 0, dialogParent);  // busy: no range, no Cancel
  dialog.setWindowModality(Qt::ApplicationModal);
  dialog.setMinimumDuration(400);
  dialog.setValue(0);  // starts the minimum-duration timer
  worker->start();
  // `finished` is queued to the loop: it is seen only once exec() runs, never lost before it.
  // User input waits (it is delivered afterwards): no menu or button can start something else
  // half-way through, while timers, sockets and repaints run.
  loop.exec(QEventLoop::ExcludeUserInputEvents);
  worker->wait();
  delete worker;
  if (failure) std::rethrow_exception(failure);
}

}  // namespace fivrs
