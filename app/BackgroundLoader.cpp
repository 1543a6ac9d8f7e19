#include "BackgroundLoader.h"

#include <QPointer>
#include <QProgressDialog>
#include <QThread>

namespace fivrs {

BackgroundLoader::BackgroundLoader(QWidget* dialogParent) : QObject(dialogParent), dialogParent_(dialogParent) {}

BackgroundLoader::~BackgroundLoader() {
  if (cancel_) *cancel_ = true;  // a running reader stops at its next progress call
}

bool BackgroundLoader::start(const QString& path) {
  if (busy_) return false;
  busy_ = true;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  dialog_ = new QProgressDialog(tr("Loading %1...").arg(path), tr("Cancel"), 0, 1000, dialogParent_);
  dialog_->setWindowModality(Qt::WindowModal);
  dialog_->setMinimumDuration(400);  // quick loads never flash a dialog
  dialog_->setAutoClose(false);
  dialog_->setAutoReset(false);
  auto cancel = cancel_;
  connect(dialog_, &QProgressDialog::canceled, this, [cancel] { *cancel = true; });

  QPointer<BackgroundLoader> self(this);
  QPointer<QProgressDialog> dialog(dialog_);
  QThread* worker = QThread::create([self, dialog, cancel, path] {
    LoadOptions options;
    options.progress = [dialog, cancel](double fraction, const std::string& stage) {
      if (dialog) {
        QMetaObject::invokeMethod(dialog, [dialog, fraction, stage] {
          if (!dialog) return;
          dialog->setValue(static_cast<int>(fraction * 1000));
          dialog->setLabelText(QString::fromStdString(stage));
        });
      }
      return !*cancel;
    };
    auto result = std::make_shared<LoadResult>(loadDataSource(path.toStdString(), options));
    if (*cancel && !result->ok()) result->error = "cancelled";
    if (self) {
      QMetaObject::invokeMethod(self, [self, path, result] {
        if (!self) return;
        self->busy_ = false;
        if (self->dialog_) self->dialog_->deleteLater();
        self->dialog_ = nullptr;
        emit self->finished(path, result);
      });
    }
  });
  connect(worker, &QThread::finished, worker, &QObject::deleteLater);
  worker->start();
  return true;
}

}  // namespace fivrs
