#include "PacsPanel.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <map>

#include "PacsModel.h"
#include "PacsServersDialog.h"

namespace fivrs {

namespace {

enum Role { UidRole = Qt::UserRole, StudyRole, FolderRole, IsStudyRole };

QString qs(const std::string& s) { return QString::fromStdString(s); }

// DICOM's PN uses '^' between name parts.
QString personName(const std::string& pn) { return qs(pn).replace('^', ' ').trimmed(); }

QString dicomDate(const std::string& d) {
  return d.size() == 8 ? qs(d.substr(0, 4) + "-" + d.substr(4, 2) + "-" + d.substr(6, 2)) : qs(d);
}

struct FieldSpec {
  const char* name;
  const char* label;
  const char* placeholder;
};
const FieldSpec kFields[] = {
    {"patient-name", "Patient name", "SMITH* (wildcards * ?)"}, {"patient-id", "Patient ID", ""},
    {"birth-date", "Birth date", "YYYYMMDD"},                   {"date-from", "Study date from", "YYYYMMDD"},
    {"date-to", "Study date to", "YYYYMMDD"},                   {"modality", "Modality", "CT, MR..."},
    {"accession", "Accession", ""},                             {"description", "Description", "*TEMPORAL*"},
};

}  // namespace

PacsPanel::PacsPanel(PacsModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  server_ = new QComboBox(this);
  auto* servers = new QPushButton(tr("Servers..."), this);
  connect(servers, &QPushButton::clicked, this, [this] {
    PacsServersDialog dialog(model_, this);
    if (dialog.exec() == QDialog::Accepted) {
      refreshServers();
      refreshStore();
    }
  });
  connect(server_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index < 0 || index == model_->settings().current) return;
    PacsSettings s = model_->settings();
    s.current = index;
    model_->setSettings(s);
    QSettings settings;
    s.save(settings);
  });
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Server"), this));
  top->addWidget(server_, 1);
  top->addWidget(servers);

  auto* form = new QFormLayout;
  for (const FieldSpec& f : kFields) {
    auto* edit = new QLineEdit(this);
    edit->setObjectName(f.name);
    edit->setPlaceholderText(tr(f.placeholder));
    edit->setClearButtonEnabled(true);
    connect(edit, &QLineEdit::returnPressed, this, &PacsPanel::search);
    form->addRow(tr(f.label), edit);
    fields_.push_back(edit);
  }
  search_ = new QPushButton(tr("Search"), this);
  connect(search_, &QPushButton::clicked, this, &PacsPanel::search);

  results_ = new QTreeWidget(this);
  results_->setHeaderLabels({tr("Patient"), tr("ID"), tr("Date"), tr("Modality"), tr("Description"), tr("Images")});
  results_->setSelectionMode(QAbstractItemView::SingleSelection);
  connect(results_, &QTreeWidget::itemExpanded, this, &PacsPanel::onExpanded);
  connect(results_, &QTreeWidget::itemSelectionChanged, this, &PacsPanel::updateButtons);

  method_ = new QComboBox(this);
  method_->addItem(tr("C-GET"), false);
  method_->addItem(tr("C-MOVE"), true);
  method_->setToolTip(tr("C-GET brings the files on our own connection; C-MOVE asks the server to send them to our port"));
  retrieve_ = new QPushButton(tr("Retrieve"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  progress_ = new QProgressBar(this);
  progress_->setVisible(false);
  connect(retrieve_, &QPushButton::clicked, this, &PacsPanel::retrieveSelected);
  connect(cancel_, &QPushButton::clicked, model_, &PacsModel::cancelRetrieve);
  auto* retrieveRow = new QHBoxLayout;
  retrieveRow->addWidget(method_);
  retrieveRow->addWidget(retrieve_);
  retrieveRow->addWidget(cancel_);
  retrieveRow->addWidget(progress_, 1);

  stored_ = new QTreeWidget(this);
  stored_->setHeaderLabels({tr("Patient"), tr("Date"), tr("Description"), tr("Files"), tr("State"), tr("Where")});
  stored_->setSelectionMode(QAbstractItemView::SingleSelection);
  connect(stored_, &QTreeWidget::itemSelectionChanged, this, &PacsPanel::updateButtons);
  connect(stored_, &QTreeWidget::itemDoubleClicked, this, [this] { openSelected(); });
  open_ = new QPushButton(tr("Open"), this);
  delete_ = new QPushButton(tr("Delete"), this);
  connect(open_, &QPushButton::clicked, this, &PacsPanel::openSelected);
  connect(delete_, &QPushButton::clicked, this, &PacsPanel::deleteSelected);
  auto* storeRow = new QHBoxLayout;
  storeRow->addWidget(new QLabel(tr("Local store"), this), 1);
  storeRow->addWidget(open_);
  storeRow->addWidget(delete_);

  status_ = new QLabel(this);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(form);
  layout->addWidget(search_);
  layout->addWidget(results_, 2);
  layout->addLayout(retrieveRow);
  layout->addLayout(storeRow);
  layout->addWidget(stored_, 2);
  layout->addWidget(status_);

  connect(model_, &PacsModel::studiesFound, this, &PacsPanel::showStudies);
  connect(model_, &PacsModel::seriesFound, this, &PacsPanel::showSeries);
  connect(model_, &PacsModel::storeChanged, this, &PacsPanel::refreshStore);
  connect(model_, &PacsModel::retrieveProgress, this, [this](int received, int expected) {
    progress_->setVisible(true);
    progress_->setRange(0, std::max(expected, 0));
    progress_->setValue(received);
    progress_->setFormat(expected >= 0 ? tr("%v / %m files") : tr("%v files"));
  });
  connect(model_, &PacsModel::retrieveFinished, this, [this](bool, const QString& message) {
    progress_->setVisible(false);
    setStatus(message);
    updateButtons();
  });
  connect(model_, &PacsModel::pushReceived, this, &PacsPanel::setStatus);
  refreshServers();
  refreshStore();
  if (!model_->storeError().isEmpty()) setStatus(model_->storeError());
  updateButtons();
}

QLineEdit* PacsPanel::field(const QString& name) const {
  for (QLineEdit* e : fields_)
    if (e->objectName() == name) return e;
  return nullptr;
}

void PacsPanel::refreshServers() {
  const QSignalBlocker block(server_);
  server_->clear();
  for (const PacsServerEntry& e : model_->settings().servers)
    server_->addItem(QStringLiteral("%1 (%2)").arg(e.name, qs(e.server.text())));
  server_->setCurrentIndex(model_->settings().currentServer() ? model_->settings().current : -1);
  updateButtons();
}

void PacsPanel::search() {
  pacs::PacsQuery q;
  auto text = [this](const char* name) { return field(name)->text().trimmed().toStdString(); };
  q.patientName = text("patient-name");
  q.patientId = text("patient-id");
  q.birthDate = text("birth-date");
  const std::string from = text("date-from"), to = text("date-to");
  if (!from.empty() || !to.empty()) q.studyDate = from == to ? from : from + "-" + to;
  q.modality = text("modality");
  q.accessionNumber = text("accession");
  q.description = text("description");
  results_->clear();
  setStatus(tr("Searching..."));
  model_->findStudies(q);
  updateButtons();
}

void PacsPanel::showStudies(const QString& error) {
  results_->clear();
  for (const pacs::PacsRecord& r : model_->studies()) {
    auto* item = new QTreeWidgetItem(results_, {personName(r.patientName), qs(r.patientId), dicomDate(r.studyDate),
                                                qs(r.modality), qs(r.description),
                                                r.instances >= 0 ? QString::number(r.instances) : QString()});
    item->setData(0, UidRole, qs(r.studyUid));
    item->setData(0, StudyRole, qs(r.studyUid));
    item->setData(0, IsStudyRole, true);
    item->setChildIndicatorPolicy(QTreeWidgetItem::ShowIndicator);
  }
  results_->header()->resizeSections(QHeaderView::ResizeToContents);
  setStatus(error.isEmpty() ? tr("%n study(ies) found", "", int(model_->studies().size())) : error);
  updateButtons();
}

void PacsPanel::onExpanded(QTreeWidgetItem* item) {
  if (!item->data(0, IsStudyRole).toBool() || item->childCount() > 0) return;
  model_->findSeries(item->data(0, StudyRole).toString());
}

void PacsPanel::showSeries(const QString& studyUid, const QString& error) {
  if (!error.isEmpty()) {
    setStatus(error);
    return;
  }
  const auto* series = model_->seriesOf(studyUid);
  for (int i = 0; series && i < results_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* study = results_->topLevelItem(i);
    if (study->data(0, StudyRole).toString() != studyUid) continue;
    qDeleteAll(study->takeChildren());
    for (const pacs::PacsRecord& r : *series) {
      auto* item = new QTreeWidgetItem(study, {QString(), QString(), QString(), qs(r.modality), qs(r.description),
                                               r.instances >= 0 ? QString::number(r.instances) : QString()});
      item->setData(0, UidRole, qs(r.seriesUid));
      item->setData(0, StudyRole, studyUid);
      item->setData(0, IsStudyRole, false);
    }
    study->setChildIndicatorPolicy(QTreeWidgetItem::DontShowIndicatorWhenChildless);
    study->setExpanded(true);
  }
}

void PacsPanel::retrieveSelected() {
  QTreeWidgetItem* item = results_->currentItem();
  if (!item) return;
  const QString study = item->data(0, StudyRole).toString();
  const QString series = item->data(0, IsStudyRole).toBool() ? QString() : item->data(0, UidRole).toString();
  if (model_->retrieve(study, series, method_->currentData().toBool())) {
    progress_->setVisible(true);
    progress_->setRange(0, 0);
    setStatus(tr("Retrieving %1...").arg(series.isEmpty() ? tr("the study") : tr("the series")));
  }
  updateButtons();
}

void PacsPanel::refreshStore() {
  stored_->clear();
  std::map<std::string, QTreeWidgetItem*> studies;
  for (const store::StoredSeries& s : model_->storedSeries()) {
    QTreeWidgetItem*& study = studies[s.studyUid];
    if (!study) {
      study = new QTreeWidgetItem(stored_, {personName(s.patientName) + (s.patientId.empty() ? "" : " (" + qs(s.patientId) + ")"),
                                            dicomDate(s.studyDate), qs(s.studyDescription)});
      study->setData(0, StudyRole, qs(s.studyUid));
      study->setData(0, IsStudyRole, true);
      // The study's folder: the one holding its series (received), else its first series'.
      const QFileInfo folder(qs(s.folder));
      study->setData(0, FolderRole, s.owned && s.complete ? folder.path() : folder.filePath());
      study->setExpanded(true);
    }
    auto* item = new QTreeWidgetItem(study, {qs(s.modality), QString(), qs(s.seriesDescription), QString::number(s.files),
                                             s.complete ? tr("complete") : tr("INCOMPLETE"), QDir::toNativeSeparators(qs(s.folder))});
    if (!s.complete) item->setToolTip(4, tr("Part of this series did not arrive; retrieve it again"));
    item->setData(0, StudyRole, qs(s.studyUid));
    item->setData(0, UidRole, qs(s.seriesUid));
    item->setData(0, FolderRole, qs(s.folder));
    item->setData(0, IsStudyRole, false);
  }
  stored_->header()->resizeSections(QHeaderView::ResizeToContents);
  updateButtons();
}

void PacsPanel::openSelected() {
  QTreeWidgetItem* item = stored_->currentItem();
  if (!item) return;
  const QString folder = item->data(0, FolderRole).toString();
  if (item->data(0, IsStudyRole).toBool()) emit openStudyRequested(folder);
  else if (item->text(4) != tr("complete")) setStatus(tr("This series is incomplete: retrieve it again before opening it"));
  else emit openSeriesRequested(folder);
}

void PacsPanel::deleteSelected() {
  QTreeWidgetItem* item = stored_->currentItem();
  if (!item) return;
  const QString study = item->data(0, StudyRole).toString();
  if (QMessageBox::question(this, tr("Delete study"),
                            tr("Delete this study from the local store? Files received from a PACS are deleted; "
                               "imported files stay where they are.")) != QMessageBox::Yes)
    return;
  QString error;
  if (!model_->removeStudy(study, &error)) setStatus(error);
}

void PacsPanel::setStatus(const QString& text) { status_->setText(text); }

void PacsPanel::updateButtons() {
  const bool hasServer = model_->settings().currentServer() != nullptr;
  search_->setEnabled(hasServer);
  retrieve_->setEnabled(hasServer && results_->currentItem() && !model_->retrieving() && model_->store());
  cancel_->setEnabled(model_->retrieving());
  open_->setEnabled(stored_->currentItem() != nullptr);
  delete_->setEnabled(stored_->currentItem() != nullptr);
}

}  // namespace fivrs
