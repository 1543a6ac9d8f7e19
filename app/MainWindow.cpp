#include "MainWindow.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "AboutDialog.h"
#include "BackgroundLoader.h"
#include "DicomBrowserDock.h"
#include "RecordingsDock.h"
#include "app/editor/SegmentEditorModel.h"
#include "app/editor/SegmentEditorPanel.h"
#include "app/pacs/PacsModel.h"
#include "app/pacs/PacsPanel.h"
#include "devices/KeyboardMouseDevice.h"
#include "model/Document.h"
#include "core/SegmentationResampler.h"
#include "io/DataSource.h"
#include "io/DatasetWriter.h"
#include "io/FileFormats.h"
#include "widgets/DataPanel.h"
#include "widgets/RenderingPanel.h"
#include "widgets/SegmentsPanel.h"
#include "widgets/SliceView.h"
#include "widgets/View3DWidget.h"
#include "widgets/WindowLevelBar.h"

namespace fivrs {

namespace {
constexpr int kMaxRecent = 10;
constexpr int kLayoutVersion = 4;  // bump when dock names change, so old layouts are ignored

QDockWidget* makeDock(QMainWindow* window, const QString& title, const QString& name, QWidget* content) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);
  dock->setWidget(content);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  return dock;
}
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), document_(std::make_unique<Document>()), loader_(new BackgroundLoader(this)) {
  setWindowTitle(tr("FIVRS Workstation"));
  setObjectName("fivrs-main-window");
  setDockNestingEnabled(true);
  connect(loader_, &BackgroundLoader::finished, this, &MainWindow::onBackgroundLoadFinished);
  buildDocks();
  buildMenus();
  wireViews();
  defaultState_ = saveState(kLayoutVersion);
  resize(1400, 900);
  statusBar()->showMessage(tr("Ready"));
}

MainWindow::~MainWindow() {
  // Views observe the document: take them down before it goes.
  for (QDockWidget* d : docks()) delete d;
}

QList<QDockWidget*> MainWindow::docks() const { return findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly); }

QDockWidget* MainWindow::dock(const QString& objectName) const {
  return findChild<QDockWidget*>(objectName, Qt::FindDirectChildrenOnly);
}

void MainWindow::buildDocks() {
  // Every view is a dock so users can move, float, close and bring back each one; no central
  // widget, so the docks share the whole window.
  setCentralWidget(nullptr);
  view3D_ = new View3DWidget(this);
  slices_[0] = new SliceView(document_.get(), SliceOrientation::Axial, this);
  slices_[1] = new SliceView(document_.get(), SliceOrientation::Coronal, this);
  slices_[2] = new SliceView(document_.get(), SliceOrientation::Sagittal, this);
  segments_ = new SegmentsPanel(document_.get(), this);
  data_ = new DataPanel(document_.get(), this);
  dicom_ = new DicomBrowserDock(document_.get(), this);
  {
    QSettings settings;
    pacsModel_ = new PacsModel(PacsSettings::load(settings), this);
  }
  pacs_ = new PacsPanel(pacsModel_, this);
  connect(dicom_, &DicomBrowserDock::seriesLoaded, this, [this](const QString&, bool ok, const QString& message) {
    if (ok) statusBar()->showMessage(message, 10000);
    else QMessageBox::warning(this, tr("DICOM"), message);
    // Every study imported from files is listed in the local store too, where it is.
    if (ok) pacsModel_->recordImport(dicom_->scannedPath());
  });
  connect(pacs_, &PacsPanel::openSeriesRequested, this, &MainWindow::openPathInBackground);
  connect(pacs_, &PacsPanel::openStudyRequested, this, [this](const QString& folder) {
    dicom_->scan(folder);
    if (QDockWidget* d = dock("dock-dicom")) d->raise();
  });
  connect(data_, &DataPanel::openRequested, this, &MainWindow::openWithDialog);
  editorModel_ = new SegmentEditorModel(document_.get(), this);
  editor_ = new SegmentEditorPanel(editorModel_, this);
  connect(editor_, &SegmentEditorPanel::saveRequested, this, &MainWindow::saveSegmentationWithDialog);
  // Paint or Erase chosen: the slice views' left button paints the stroke instead of moving the
  // crosshair (Slicer's behaviour with an effect active).
  connect(editor_, &SegmentEditorPanel::brushChanged, this, [this](bool active, double diameterMm) {
    SliceView::Tool tool;
    if (active) {
      tool.diameterMm = diameterMm;
      tool.pointer = [model = editorModel_](const Vec3& lps, SliceView::ToolPhase phase) {
        model->brushPoint(lps, phase == SliceView::ToolPhase::Release);
      };
    }
    for (SliceView* v : slices_) v->setTool(tool);
  });

  QDockWidget* d3 = makeDock(this, tr("3D view"), "dock-3d", view3D_);
  QDockWidget* dAx = makeDock(this, tr("Axial"), "dock-axial", slices_[0]);
  QDockWidget* dCo = makeDock(this, tr("Coronal"), "dock-coronal", slices_[1]);
  QDockWidget* dSa = makeDock(this, tr("Sagittal"), "dock-sagittal", slices_[2]);
  QDockWidget* dSeg = makeDock(this, tr("Segments"), "dock-segments", segments_);
  QDockWidget* dData = makeDock(this, tr("Data"), "dock-data", data_);
  QDockWidget* dDicom = makeDock(this, tr("DICOM browser"), "dock-dicom", dicom_);
  QDockWidget* dPacs = makeDock(this, tr("PACS"), "dock-pacs", pacs_);
  QDockWidget* dEditor = makeDock(this, tr("Segment editor"), "dock-segment-editor", editor_);
  QDockWidget* dRender = makeDock(this, tr("Rendering"), "dock-rendering", new RenderingPanel(view3D_, this));
  const DrillingPanels drilling = buildDrilling();
  QDockWidget* dDrill = makeDock(this, tr("Drill"), "dock-drill", drilling.drill);
  QDockWidget* dDevices = makeDock(this, tr("Devices"), "dock-devices", drilling.devices);
  QDockWidget* dMetrics = makeDock(this, tr("Metrics"), "dock-metrics", drilling.metrics);
  QDockWidget* dRecordings = makeDock(this, tr("Recordings"), "dock-recordings", drilling.recordings);
  QDockWidget* dSession = makeDock(this, tr("Session"), "dock-session", drilling.session);

  // Slicer's "four-up": 3D top left, axial top right, coronal bottom left, sagittal bottom
  // right; panels on the left.
  addDockWidget(Qt::LeftDockWidgetArea, dData);
  addDockWidget(Qt::LeftDockWidgetArea, dSeg);
  splitDockWidget(dData, dSeg, Qt::Vertical);
  tabifyDockWidget(dData, dDicom);
  tabifyDockWidget(dData, dPacs);
  dData->raise();
  addDockWidget(Qt::LeftDockWidgetArea, dEditor);
  tabifyDockWidget(dSeg, dEditor);
  addDockWidget(Qt::LeftDockWidgetArea, dRender);
  tabifyDockWidget(dSeg, dRender);
  addDockWidget(Qt::LeftDockWidgetArea, dDrill);
  tabifyDockWidget(dSeg, dDrill);
  addDockWidget(Qt::LeftDockWidgetArea, dDevices);
  tabifyDockWidget(dData, dDevices);
  dData->raise();
  // A replay is watched in the 3D view: its dock sits with the panels, not over the view.
  addDockWidget(Qt::LeftDockWidgetArea, dRecordings);
  tabifyDockWidget(dSeg, dRecordings);
  addDockWidget(Qt::LeftDockWidgetArea, dSession);
  tabifyDockWidget(dSeg, dSession);
  dSeg->raise();
  dSeg->raise();
  addDockWidget(Qt::RightDockWidgetArea, d3);
  splitDockWidget(d3, dAx, Qt::Horizontal);
  splitDockWidget(d3, dCo, Qt::Vertical);
  splitDockWidget(dAx, dSa, Qt::Vertical);
  // Metrics are read beside the 3D view, not in the narrow panel column.
  tabifyDockWidget(d3, dMetrics);
  d3->raise();

  auto* toolbar = addToolBar(tr("Slice display"));
  toolbar->setObjectName("toolbar-slice-display");
  toolbar->addWidget(new WindowLevelBar(document_.get(), toolbar));
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open..."), QKeySequence::Open, this, &MainWindow::openWithDialog);
  file->addAction(tr("Open DICOM &folder..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("DICOM folder"));
    if (dir.isEmpty()) return;
    dock("dock-dicom")->show();
    dock("dock-dicom")->raise();
    dicom_->scan(dir);
  });
  QMenu* demo = file->addMenu(tr("Open &demo"));
  for (const char* spacing : {"0.2", "0.1"}) {
    const QString uri = spacing == QString("0.2") ? "demo:temporal-bone" : QString("demo:temporal-bone?spacing=%1").arg(spacing);
    demo->addAction(tr("Temporal bone (%1 mm voxels)").arg(spacing), this, [this, uri] {
      QString error;
      if (!openPath(uri, &error)) QMessageBox::warning(this, tr("Open demo"), error);
    });
  }
  recentMenu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addAction(tr("Open segmentation for this &volume..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Segmentation for the current volume"), QString(),
                                                      tr("Segmentations (%1);;All files (*)").arg(QString::fromStdString(readablePatterns(true))));
    QString error;
    if (!path.isEmpty() && !openSegmentationForActive(path, &error)) QMessageBox::warning(this, tr("Open segmentation"), error);
  });
  file->addSeparator();
  file->addAction(tr("Save segmentation &as..."), QKeySequence::SaveAs, this, &MainWindow::saveSegmentationWithDialog);
  file->addAction(tr("Open &recording..."), this, [this] {
    if (QDockWidget* d = dock("dock-recordings")) { d->show(); d->raise(); }
    recordings_->openFileWithDialog();
  });
  file->addAction(tr("Add recording to &metrics..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Recording"), QString(), tr("FIVRS recording (*.h5)"));
    if (path.isEmpty()) return;
    QString error;
    if (!addRecordingToMetrics(path, &error)) QMessageBox::warning(this, tr("Metrics"), error);
    else if (QDockWidget* d = dock("dock-metrics")) { d->show(); d->raise(); }
  });
  file->addSeparator();
  file->addAction(tr("Save &screenshot..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), this,
                  &MainWindow::saveScreenshotWithDialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : docks()) viewMenu_->addAction(d->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(tr("Reset 3D &camera"), this, [this] { view3D_->resetCamera(); view3D_->render(); });
  viewMenu_->addAction(tr("Reset &layout"), this, &MainWindow::resetLayout);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard and mouse"), QKeySequence::HelpContents, this, &MainWindow::showShortcuts);
  help->addAction(tr("&About FIVRS Workstation"), this, [this] { AboutDialog(this).exec(); });
}

void MainWindow::wireViews() {
  Document* doc = document_.get();
  connect(doc, &Document::activeDatasetChanged, this, [this, doc] {
    auto d = doc->activeDataset();
    view3D_->setDataset(d);
    if (d) view3D_->setCrosshair(doc->crosshair.get());
    view3D_->render();
    setWindowTitle(d ? tr("FIVRS Workstation - %1").arg(QString::fromStdString(d->name)) : tr("FIVRS Workstation"));
  });
  connect(doc, &Document::segmentationReplaced, this, [this, doc](int index) {
    if (index != doc->activeIndex()) return;
    view3D_->setDataset(nullptr);  // new labels: rebuild the 3D scene from scratch
    view3D_->setDataset(doc->activeDataset());
    view3D_->render();
  });
  connect(doc, &Document::voxelsChanged, view3D_, &View3DWidget::updateVoxels);
  connect(doc, &Document::segmentChanged, this, [this] {
    view3D_->updateSegmentAppearance();
    view3D_->render();
  });
  crosshairSubscription_ = doc->crosshair.observe([this](const Vec3& p) {
    view3D_->setCrosshair(p);
    view3D_->render();
  });
}

bool MainWindow::openPath(const QString& path, QString* error) {
  QElapsedTimer timer;
  timer.start();
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const LoadResult result = loadDataSource(path.toStdString());
  QApplication::restoreOverrideCursor();
  return acceptLoad(path, result, timer.elapsed() / 1000.0, error);
}

void MainWindow::openPathInBackground(const QString& path) {
  if (loader_->busy()) {
    QMessageBox::information(this, tr("Open"), tr("Another data set is still loading; wait for it or cancel it."));
    return;
  }
  loadTimer_.start();
  loader_->start(path);
}

void MainWindow::onBackgroundLoadFinished(const QString& path, std::shared_ptr<const LoadResult> result) {
  QString error;
  if (result->error == "cancelled") statusBar()->showMessage(tr("Loading %1 cancelled").arg(path), 10000);
  else if (!acceptLoad(path, *result, loadTimer_.elapsed() / 1000.0, &error)) QMessageBox::warning(this, tr("Open"), error);
}

bool MainWindow::acceptLoad(const QString& path, const LoadResult& result, double seconds, QString* error) {
  if (!result.ok()) {
    if (error) *error = QString::fromStdString(result.error.empty() ? "no volume found in " + result.path : result.error);
    return false;
  }
  for (const auto& d : result.datasets) document_->addDataset(d);
  addRecent(path);
  QString message = tr("Loaded %1 in %2 s").arg(path).arg(seconds, 0, 'f', 2);
  if (!result.rejected.empty()) message += tr("; %1 input(s) rejected").arg(result.rejected.size());
  statusBar()->showMessage(message, 10000);
  return true;
}

void MainWindow::openWithDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open scan or segmentation"), QString(),
      tr("Scans (%1);;All files (*)").arg(QString::fromStdString(readablePatterns())));
  if (path.isEmpty()) return;
  openPathInBackground(path);
}

bool MainWindow::openSegmentationForActive(const QString& path, QString* error) {
  auto reference = document_->activeDataset();
  if (!reference) {
    if (error) *error = tr("Open a volume first; the segmentation is shown on it.");
    return false;
  }
  const LoadResult result = loadDataSource(path.toStdString());
  if (!result.ok()) {
    if (error) *error = QString::fromStdString(result.error);
    return false;
  }
  // The reference keeps its own object: work on a copy, then hand the document the result.
  Dataset updated = *reference;
  const std::size_t warningsBefore = reference->warnings.size();
  std::string why;
  if (!attachSegmentation(updated, *result.datasets.front(), &why)) {
    if (error) *error = QString::fromStdString(why);
    return false;
  }
  const bool resampled = updated.warnings.size() > warningsBefore;
  document_->setSegmentation(document_->activeIndex(), updated.segmentation, updated.warnings);
  statusBar()->showMessage(resampled
                               ? tr("Segmentation %1 resampled onto %2 (grids differ)").arg(path, QString::fromStdString(reference->name))
                               : tr("Segmentation %1 shown on %2").arg(path, QString::fromStdString(reference->name)),
                           10000);
  return true;
}

bool MainWindow::saveSegmentation(const QString& path, QString* error) {
  auto d = document_->activeDataset();
  std::string why = "nothing is open";
  if (d && writeDataset(*d, path.toStdString(), &why)) return true;
  if (error) *error = QString::fromStdString(why);
  return false;
}

void MainWindow::saveSegmentationWithDialog() {
  auto d = document_->activeDataset();
  if (!d || !d->segmentation) {
    QMessageBox::information(this, tr("Save segmentation"), tr("The current data set has no segmentation to save."));
    return;
  }
  QString filter;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save segmentation"), QString::fromStdString(d->name) + ".seg.nrrd",
                                                    QString::fromStdString(writeFilters(FormatContents::Segmentation)), &filter);
  if (path.isEmpty()) return;
  QString error;
  if (!saveSegmentation(path, &error)) QMessageBox::warning(this, tr("Save segmentation"), error);
  else statusBar()->showMessage(tr("Saved %1").arg(path), 10000);
}

void MainWindow::saveScreenshotWithDialog() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "fivrs.png", tr("PNG image (*.png)"));
  if (path.isEmpty()) return;
  if (!grab().save(path)) QMessageBox::warning(this, tr("Screenshot"), tr("Could not write %1: check the folder is writable.").arg(path));
}

QStringList MainWindow::recentPaths() const { return QSettings().value("recent/paths").toStringList(); }

void MainWindow::addRecent(const QString& path) {
  QStringList paths = recentPaths();
  paths.removeAll(path);
  paths.prepend(path);
  while (paths.size() > kMaxRecent) paths.removeLast();
  QSettings().setValue("recent/paths", paths);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList paths = recentPaths();
  for (const QString& p : paths) {
    recentMenu_->addAction(p, this, [this, p] { openPathInBackground(p); });
  }
  recentMenu_->setEnabled(!paths.isEmpty());
}

void MainWindow::resetLayout() {
  for (QDockWidget* d : docks()) d->setFloating(false);
  restoreState(defaultState_, kLayoutVersion);
  for (QDockWidget* d : docks()) d->show();
  applyDefaultDockSizes();
}

void MainWindow::applyDefaultDockSizes() {
  // Panels take over a quarter of the width; the four views share the rest equally.
  const int w = width(), h = height();
  resizeDocks({dock("dock-data"), dock("dock-3d"), dock("dock-axial")}, {w * 28 / 100, w * 36 / 100, w * 36 / 100}, Qt::Horizontal);
  resizeDocks({dock("dock-3d"), dock("dock-coronal")}, {h / 2, h / 2}, Qt::Vertical);
  resizeDocks({dock("dock-axial"), dock("dock-sagittal")}, {h / 2, h / 2}, Qt::Vertical);
  resizeDocks({dock("dock-data"), dock("dock-segments")}, {h / 5, h * 4 / 5}, Qt::Vertical);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // Dock sizes need the window's real size, known only once it is shown.
  if (!layoutRestored_ && !defaultSizesApplied_) {
    defaultSizesApplied_ = true;
    applyDefaultDockSizes();
  }
}

void MainWindow::saveLayoutSettings() const {
  QSettings s;
  s.setValue("layout/state", saveState(kLayoutVersion));
  s.setValue("layout/geometry", saveGeometry());
}

void MainWindow::restoreLayoutSettings() {
  QSettings s;
  if (s.contains("layout/geometry")) restoreGeometry(s.value("layout/geometry").toByteArray());
  if (s.contains("layout/state")) layoutRestored_ = restoreState(s.value("layout/state").toByteArray(), kLayoutVersion);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveLayoutSettings();
  QMainWindow::closeEvent(event);
}

void MainWindow::showShortcuts() {
  QMessageBox::information(this, tr("Keyboard and mouse"), tr(
      "<b>Slice views</b><br>"
      "Left click / drag: move the crosshair (all views follow)<br>"
      "Mouse wheel, Up/Down: next/previous slice; PageUp/PageDown: 10 % of the slices<br>"
      "Right drag: window (left/right) and level (up/down)<br>"
      "Ctrl + wheel: zoom; middle drag: pan; R: reset zoom<br><br>"
      "<b>3D view</b><br>"
      "Left drag: rotate; Shift + left drag or middle drag: pan; wheel or right drag: zoom<br>"
      "R: reset the camera (anterior view, superior up)<br><br>"
      "<b>Segments panel</b><br>"
      "Tick 2D / 3D to show or hide; double-click a colour, name or opacity to edit it<br><br>"
      "<b>Window</b><br>"
      "Ctrl+O open, Ctrl+Shift+S screenshot, Ctrl+Q quit; View menu: bring back closed docks, reset layout<br><br>"
      "<b>Drilling</b> (Drill dock: Start session)<br>") +
      devices::KeyboardMouseDevice::helpText().toHtmlEscaped().replace("\n", "<br>"));
}

}  // namespace fivrs
