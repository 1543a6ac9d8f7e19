// MainWindow's drilling part: the live session over the active data set, its sound, the keyboard
// as a drilling device on the 3D view, the Drill dock, and the drill drawn in the 3D view.
#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <cmath>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "app/drilling/CameraFrame.h"
#include "app/drilling/DrillDevices.h"
#include "DrillDock.h"
#include "model/Document.h"
#include "app/drilling/DrillSession.h"
#include "app/drilling/DrillSoundPlayer.h"
#include "MetricsDock.h"
#include "RecordingsDock.h"
#include "ReplayModel.h"
#include "RunResponsively.h"
#include "SessionDock.h"
#include "SessionSupervisor.h"
#include "io/replay/RecordingMetrics.h"
#include "io/recording/SessionReader.h"
#include "MainWindow.h"
#include "devices/DeviceMonitor.h"
#include "devices/DevicesModel.h"
#include "devices/HapticDevice.h"
#include "devices/InputMixer.h"
#include "devices/KeyboardMouseDevice.h"
#include "io/DatasetWriter.h"
#include "widgets/DevicesPanel.h"
#include "widgets/SliceView.h"
#include "widgets/View3DWidget.h"
#include "widgets/VtkBridgeWidget.h"

namespace fivrs {


MainWindow::DrillingPanels MainWindow::buildDrilling() {
  sound_ = new DrillSoundPlayer({}, this);
  drillSession_ = new DrillSession(document_.get(), this);
  drillSession_->setSound(sound_);
  // Keys drive the drill only while the 3D view has focus; plugged-in devices join as they come.
  drillDevices_ = new DrillDevices(drillSession_, view3D_->bridge(), this);
  devicesModel_ = new devices::DevicesModel(this);
  devicesModel_->addDevice(drillDevices_->keyboard());
  auto* devicesPanel = new DevicesPanel(devicesModel_, drillSession_->mixer(), this);
  connect(drillDevices_, &DrillDevices::deviceConnected, this, [this](devices::InputDevice* d) {
    devicesModel_->addDevice(d);
    statusBar()->showMessage(tr("Device connected: %1").arg(d->displayName()), 5000);
  });
  connect(drillDevices_->monitor(), &devices::DeviceMonitor::backendChanged, devicesPanel, &DevicesPanel::setBackendText);
  devicesPanel->setBackendText(drillDevices_->monitor()->backendDescription());
  connect(drillDevices_->monitor(), &devices::DeviceMonitor::hapticStatusChanged, devicesPanel, &DevicesPanel::setHapticStatus);
  devicesPanel->setHapticStatus(drillDevices_->monitor()->hapticStatus());
  devicesPanel->setMonitor(drillDevices_->monitor());

  auto* dock = new DrillDock(drillSession_, sound_, this);
  connect(dock, &DrillDock::saveRequested, this, &MainWindow::saveDrilledWithDialog);
  connect(drillSession_, &DrillSession::stateUpdated, this, &MainWindow::showDrillState);
  connect(drillSession_, &DrillSession::warningChanged, this, [this](const QString& text) {
    view3D_->setOverlayText(text);
    for (SliceView* v : slices_) v->setOverlayText(text);
    if (!text.isEmpty()) statusBar()->showMessage(text, 3000);
  });
  connect(drillSession_, &DrillSession::activeChanged, this, [this](bool active) {
    if (active) {
      view3D_->bridge()->setFocus();
      statusBar()->showMessage(tr("Drilling: click the 3D view and use the keys (Help > Keyboard and mouse), "
                                  "or a pedal / SpaceMouse / haptic device"), 8000);
    } else {
      view3D_->hideDrill();
      view3D_->setOverlayText(QString());
      for (SliceView* v : slices_) v->setOverlayText(QString());
    }
  });
  // Not a modal box: the trainee's hands are on the devices. The 3D view says it where they look.
  connect(drillSession_->mixer(), &devices::InputMixer::commandDeviceLost, this, [this](const QString& message) {
    statusBar()->showMessage(message, 10000);
    const QString text = tr("Drill stopped: %1").arg(message);
    view3D_->setOverlayText(text);
    QTimer::singleShot(6000, this, [this, text] {
      if (view3D_->overlayText() == text) view3D_->setOverlayText(drillSession_->warningText());
    });
  });
  // Each recorded session lands in the Metrics dock when it ends; older ones are added from it.
  metrics_ = new MetricsDock(this);
  connect(drillSession_, &DrillSession::activeChanged, this, [this](bool active) {
    if (active || drillSession_->recordedFiles().isEmpty()) return;
    QString error;
    if (!addRecordingToMetrics(drillSession_->recordedFiles().front(), &error))
      statusBar()->showMessage(tr("Metrics: %1").arg(error), 8000);
  });
  // Replays carve a copy of the anatomy in the same views; the warning goes where the live one does.
  recordings_ = new RecordingsDock(document_.get(), view3D_, this);
  drillSession_->setDrillRefusal([this](const Dataset& d) {
    if (recordings_->model()->dataset().get() != &d) return QString();
    return tr("'%1' is a replay of a recording: drilling it would take over the replay. Select the anatomy "
              "itself in the Data panel (or open it) to drill it.").arg(QString::fromStdString(d.name));
  });
  connect(recordings_, &RecordingsDock::statusMessage, this, [this](const QString& t) { statusBar()->showMessage(t, 5000); });
  connect(recordings_, &RecordingsDock::warningChanged, this, [this](const QString& t) {
    for (SliceView* v : slices_) v->setOverlayText(t);
  });
  // The immersive session runs as its own process; its recordings land in the Metrics dock too.
  auto* supervisor = new SessionSupervisor(this);
  connect(supervisor, &SessionSupervisor::stateChanged, this, [this, supervisor](SessionSupervisor::State state) {
    if (supervisor->running() || supervisor->recordingFiles().isEmpty()) return;
    statusBar()->showMessage(tr("Immersive session: %1").arg(SessionSupervisor::stateText(state)), 8000);
    QString error;
    if (!addRecordingToMetrics(supervisor->recordingFiles().front(), &error))
      statusBar()->showMessage(tr("Metrics: %1").arg(error), 8000);
  });
  auto* sessionDock = new SessionDock(document_.get(), supervisor, this);
  return {dock, devicesPanel, metrics_, recordings_, sessionDock};
}

bool MainWindow::addRecordingToMetrics(const QString& path, QString* error) {
  struct Computed {
    QString label;
    sim::MetricsInput input;
    sim::SessionMetrics metrics;
  };
  try {
    // Reading a long session and its gaze frames takes seconds: off the GUI thread.
    Computed c = runResponsively<Computed>(this, tr("Computing the metrics of %1...").arg(QDir::toNativeSeparators(path)), [&] {
      const recording::Recording rec = recording::readRecording(path.toStdString());
      Computed out;
      out.input = recording::metricsInput(rec);
      out.metrics = sim::computeSessionMetrics(out.input);
      out.label = QString::fromStdString(rec.meta.participant + " " + rec.meta.sessionId);
      return out;
    });
    metrics_->addSession(c.label, c.metrics, c.input, path);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

void MainWindow::showDrillState() {
  // The drill belongs to the view only while it shows the drilled data set (not a replay).
  if (drillSession_->active() && document_->activeDataset() == drillSession_->dataset()) showDrillIn(view3D_, drillSession_);
  else drillSession_->mixer()->setMotionFrame(cameraFrame(view3D_->renderer()->GetActiveCamera()));
}

void MainWindow::saveDrilledWithDialog() {
  const std::shared_ptr<Dataset> drilled = drillSession_->drilledDataset();
  if (!drilled) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save drilled anatomy"),
                                                    QString::fromStdString(drilled->name) + "-drilled.seg.nrrd",
                                                    tr("3D Slicer segmentation (*.seg.nrrd)"));
  if (path.isEmpty()) return;
  std::string error;
  if (!writeDataset(*drilled, path.toStdString(), &error))
    QMessageBox::warning(this, tr("Save drilled anatomy"), QString::fromStdString(error));
  else
    statusBar()->showMessage(tr("Saved %1").arg(path), 8000);
}

}  // namespace fivrs
