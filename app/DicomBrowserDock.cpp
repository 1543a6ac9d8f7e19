#include "DicomBrowserDock.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardItemModel>
#include <QThread>
#include <QTreeView>
#include <QVBoxLayout>
#include <map>

#include "model/Document.h"
#include "core/SliceImager.h"

namespace fivrs {

namespace {
enum Column { Name, Id, Date, Modality, Description, Images, Warnings, ColumnCount };
constexpr int kUidRole = Qt::UserRole + 1;

// Runs `work` on a new thread and `done(result)` back on `receiver`'s thread, unless it is gone.
template <typename Result, typename Work, typename Done>
void runInBackground(QObject* receiver, Work work, Done done) {
  QPointer<QObject> guard(receiver);
  QThread* t = QThread::create([guard, work, done] {
    auto result = std::make_shared<Result>(work());
    if (guard) QMetaObject::invokeMethod(guard, [guard, done, result] { if (guard) done(result); });
  });
  QObject::connect(t, &QThread::finished, t, &QObject::deleteLater);
  t->start();
}

QImage middleSliceThumbnail(const Dataset& d, int size) {
  SliceDisplaySettings display;
  const auto [lo, hi] = d.image->range();
  display.windowLevel.set({std::max(hi - lo, 1.0), (hi + lo) / 2});
  const SliceAxes axes = SliceAxes::forOrientation(SliceOrientation::Axial, d.geometry());
  const SliceImage s = SliceImager::render(d, axes, axes.sliceCount(d.geometry()) / 2, display);
  const QImage img(reinterpret_cast<const uchar*>(s.argb.data()), s.width, s.height, s.width * 4, QImage::Format_ARGB32);
  return img.scaled(size, size, Qt::KeepAspectRatio, Qt::SmoothTransformation);  // a deep copy
}
}  // namespace

DicomBrowserDock::DicomBrowserDock(Document* document, QWidget* parent)
    : QWidget(parent), document_(document), model_(new QStandardItemModel(0, ColumnCount, this)) {
  setObjectName("dicom-browser");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* top = new QHBoxLayout;
  auto* scanButton = new QPushButton(tr("Scan folder..."), this);
  connect(scanButton, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("DICOM folder"));
    if (!dir.isEmpty()) scan(dir);
  });
  status_ = new QLabel(tr("Scan a folder or DICOMDIR to list its series"), this);
  top->addWidget(scanButton);
  top->addWidget(status_, 1);
  layout->addLayout(top);

  model_->setHorizontalHeaderLabels({tr("Name"), tr("ID"), tr("Date"), tr("Modality"), tr("Description"), tr("Images"), tr("Warnings")});
  tree_ = new QTreeView(this);
  tree_->setModel(model_);
  tree_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  tree_->setSelectionBehavior(QAbstractItemView::SelectRows);
  tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(tree_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &DicomBrowserDock::onSelectionChanged);
  connect(tree_, &QTreeView::doubleClicked, this, [this](const QModelIndex& i) {
    const QString uid = i.siblingAtColumn(0).data(kUidRole).toString();
    if (!uid.isEmpty()) loadSeries(uid);
  });
  layout->addWidget(tree_, 1);

  auto* bottom = new QHBoxLayout;
  thumbnail_ = new QLabel(this);
  thumbnail_->setFixedSize(128, 128);
  thumbnail_->setAlignment(Qt::AlignCenter);
  thumbnail_->setStyleSheet("background: black; color: gray;");
  bottom->addWidget(thumbnail_);
  auto* actions = new QVBoxLayout;
  progress_ = new QProgressBar(this);
  progress_->setVisible(false);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setVisible(false);
  connect(cancel_, &QPushButton::clicked, this, [this] { if (cancelFlag_) *cancelFlag_ = true; });
  load_ = new QPushButton(tr("Load series"), this);
  load_->setEnabled(false);
  connect(load_, &QPushButton::clicked, this, [this] {
    const QModelIndexList rows = tree_->selectionModel()->selectedRows();
    if (!rows.isEmpty()) loadSeries(rows.first().data(kUidRole).toString());
  });
  actions->addWidget(progress_);
  actions->addWidget(cancel_);
  actions->addStretch(1);
  actions->addWidget(load_);
  bottom->addLayout(actions, 1);
  layout->addLayout(bottom);
}

DicomBrowserDock::~DicomBrowserDock() {
  if (cancelFlag_) *cancelFlag_ = true;
}

void DicomBrowserDock::setBusy(bool busy, const QString& what) {
  busy_ = busy;
  progress_->setVisible(busy);
  cancel_->setVisible(busy);
  if (busy) progress_->setRange(0, 0);
  status_->setText(what);
}

void DicomBrowserDock::scan(const QString& path) {
  if (busy_) return;
  path_ = path;
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  setBusy(true, tr("Scanning %1...").arg(path));
  auto cancel = cancelFlag_;
  QPointer<QProgressBar> bar(progress_);
  struct Scan { std::vector<DicomSeriesInfo> series; std::string error; };
  runInBackground<Scan>(this, [path, cancel, bar] {
    Scan s;
    s.series = scanDicomSeries(path.toStdString(), cancel.get(), [bar](int done, int total) {
      QMetaObject::invokeMethod(bar, [bar, done, total] { if (bar) { bar->setRange(0, total); bar->setValue(done); } });
    }, &s.error);
    return s;
  }, [this, cancel](std::shared_ptr<Scan> s) {
    series_ = std::move(s->series);
    const bool cancelled = *cancel;
    setBusy(false, cancelled ? tr("Scan cancelled") : !s->error.empty() ? QString::fromStdString(s->error)
                                                    : tr("%1 series in %2").arg(series_.size()).arg(path_));
    fillTree();
    emit listingReady();
  });
}

void DicomBrowserDock::fillTree() {
  model_->removeRows(0, model_->rowCount());
  // Patient > study (StudyInstanceUID) > series.
  std::map<std::string, QStandardItem*> patients, studies;
  for (const DicomSeriesInfo& s : series_) {
    const std::string pKey = s.patientId + "\x1f" + s.patientName;
    QStandardItem*& patient = patients[pKey];
    if (!patient) {
      patient = new QStandardItem(QString::fromStdString(s.patientName.empty() ? "(no name)" : s.patientName));
      model_->appendRow({patient, new QStandardItem(QString::fromStdString(s.patientId))});
    }
    const std::string sKey = pKey + "\x1f" + s.studyUid;
    QStandardItem*& study = studies[sKey];
    if (!study) {
      study = new QStandardItem(QString::fromStdString(s.studyDescription.empty() ? "(study)" : s.studyDescription));
      patient->appendRow({study, new QStandardItem(), new QStandardItem(QString::fromStdString(s.studyDate))});
    }
    QStringList warnings;
    for (const Warning& w : s.warnings) warnings << QString::fromStdString(w.code);
    auto* name = new QStandardItem(QString::fromStdString(s.seriesNumber.empty() ? s.modality : "Series " + s.seriesNumber));
    name->setData(QString::fromStdString(s.seriesUid), kUidRole);
    QString tooltip;
    for (const Warning& w : s.warnings) tooltip += QString::fromStdString(w.code + ": " + w.message) + "\n";
    QList<QStandardItem*> row{name, new QStandardItem(QString::fromStdString(s.seriesUid)), new QStandardItem(),
                              new QStandardItem(QString::fromStdString(s.modality)),
                              new QStandardItem(QString::fromStdString(s.description)),
                              new QStandardItem(QString::number(s.images)), new QStandardItem(warnings.join(", "))};
    for (QStandardItem* item : row) {
      item->setToolTip(tooltip.trimmed());
      if (!s.loadable) item->setForeground(Qt::gray);
    }
    study->appendRow(row);
  }
  tree_->expandAll();
}

void DicomBrowserDock::onSelectionChanged() {
  const QModelIndexList rows = tree_->selectionModel()->selectedRows();
  const QString uid = rows.isEmpty() ? QString() : rows.first().data(kUidRole).toString();
  load_->setEnabled(!uid.isEmpty());
  if (!uid.isEmpty()) preview(uid);
}

void DicomBrowserDock::readSeries(const QString& uid, std::function<void(std::shared_ptr<const LoadResult>)> done) {
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  setBusy(true, tr("Reading series %1...").arg(uid));
  auto cancel = cancelFlag_;
  const QString path = path_;
  runInBackground<LoadResult>(this, [path, uid, cancel] {
    LoadOptions o;
    o.seriesUid = uid.toStdString();
    o.progress = [cancel](double, const std::string&) { return !*cancel; };
    return readDicom(path.toStdString(), o);
  }, [this, uid, done](std::shared_ptr<LoadResult> r) {
    setBusy(false, r->ok() ? tr("Series %1: %2").arg(uid, QString::fromStdString(r->datasets[0]->name))
                           : QString::fromStdString(r->error));
    previewUid_ = uid;  // kept: loading the previewed series needs no second read
    previewResult_ = r;
    done(r);
  });
}

void DicomBrowserDock::preview(const QString& uid) {
  if (busy_ || uid == previewUid_) return;
  readSeries(uid, [this](std::shared_ptr<const LoadResult> r) {
    if (r->ok()) thumbnail_->setPixmap(QPixmap::fromImage(middleSliceThumbnail(*r->datasets[0], thumbnail_->width())));
    else thumbnail_->setText(tr("no preview"));
  });
}

void DicomBrowserDock::loadSeries(const QString& uid) {
  auto add = [this, uid](std::shared_ptr<const LoadResult> r) {
    if (!r->ok()) {
      emit seriesLoaded(uid, false, QString::fromStdString(r->error));
      return;
    }
    for (const auto& d : r->datasets) document_->addDataset(d);
    emit seriesLoaded(uid, true, tr("Loaded series %1").arg(uid));
  };
  if (uid == previewUid_ && previewResult_) add(previewResult_);
  else if (!busy_) readSeries(uid, add);
}

}  // namespace fivrs
