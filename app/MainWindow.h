#pragma once
// The workstation window: dockable views and panels on one Document, menus, persisted layout.
#include <QElapsedTimer>
#include <QMainWindow>
#include <QStringList>
#include <memory>

#include "core/SliceImager.h"
#include "core/Property.h"

class QDockWidget;
class QMenu;

namespace fivrs {

class Document;
class SliceView;
class View3DWidget;
class SegmentsPanel;
class DataPanel;
class BackgroundLoader;
class DicomBrowserDock;
class DrillDevices;
class DrillSession;
class DrillSoundPlayer;
class MetricsDock;
class PacsModel;
class SegmentEditorModel;
class SegmentEditorPanel;
class PacsPanel;
class RecordingsDock;
struct LoadResult;
namespace devices {
class DevicesModel;
}

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  Document* document() const { return document_.get(); }
  View3DWidget* view3D() const { return view3D_; }
  SliceView* sliceView(SliceOrientation o) const { return slices_[static_cast<int>(o)]; }
  SegmentsPanel* segmentsPanel() const { return segments_; }
  DicomBrowserDock* dicomBrowser() const { return dicom_; }
  PacsPanel* pacsPanel() const { return pacs_; }
  SegmentEditorPanel* segmentEditor() const { return editor_; }
  DrillSession* drillSession() const { return drillSession_; }
  RecordingsDock* recordingsDock() const { return recordings_; }
  QDockWidget* dock(const QString& objectName) const;
  QList<QDockWidget*> docks() const;

  // Loads PATH (file, folder or demo URI) and shows it; on failure returns false with a
  // user-readable *error and changes nothing.
  bool openPath(const QString& path, QString* error);
  // The same on a worker thread with progress and Cancel (menus and the Data panel use this).
  void openPathInBackground(const QString& path);
  QStringList recentPaths() const;
  // Shows the segmentation in PATH on the active volume (resampled when the grids differ).
  bool openSegmentationForActive(const QString& path, QString* error);
  // Writes the active data set's segmentation (.seg.nrrd or ADF .yaml, by the ending).
  bool saveSegmentation(const QString& path, QString* error);

  void resetLayout();
  // Dock arrangement and window geometry, as persisted in QSettings.
  void saveLayoutSettings() const;
  void restoreLayoutSettings();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void buildDocks();
  // The drilling session, its sound, the keyboard as a device and the Drill dock's content
  // (MainWindowDrilling.cpp).
  // The content of the docks drilling brings: Drill, Devices, Metrics, Recordings, Session.
  struct DrillingPanels {
    QWidget* drill;
    QWidget* devices;
    QWidget* metrics;
    QWidget* recordings;
    QWidget* session;  // the immersive session's launcher and monitor
  };
  DrillingPanels buildDrilling();
  // Reads a recording and adds its skill metrics to the Metrics dock; false with *error.
  bool addRecordingToMetrics(const QString& path, QString* error);
  void showDrillState();
  void saveDrilledWithDialog();
  void applyDefaultDockSizes();
  void buildMenus();
  void wireViews();
  void openWithDialog();
  void saveScreenshotWithDialog();
  void saveSegmentationWithDialog();
  void addRecent(const QString& path);
  // Adds what a load produced; false with *error when it produced nothing.
  void onBackgroundLoadFinished(const QString& path, std::shared_ptr<const LoadResult> result);
  bool acceptLoad(const QString& path, const LoadResult& result, double seconds, QString* error);
  void rebuildRecentMenu();
  void showShortcuts();

  std::unique_ptr<Document> document_;
  View3DWidget* view3D_ = nullptr;
  SliceView* slices_[3] = {nullptr, nullptr, nullptr};
  SegmentsPanel* segments_ = nullptr;
  DataPanel* data_ = nullptr;
  DicomBrowserDock* dicom_ = nullptr;
  PacsModel* pacsModel_ = nullptr;
  PacsPanel* pacs_ = nullptr;
  SegmentEditorModel* editorModel_ = nullptr;
  SegmentEditorPanel* editor_ = nullptr;
  DrillSession* drillSession_ = nullptr;
  DrillSoundPlayer* sound_ = nullptr;
  MetricsDock* metrics_ = nullptr;
  RecordingsDock* recordings_ = nullptr;
  DrillDevices* drillDevices_ = nullptr;
  devices::DevicesModel* devicesModel_ = nullptr;
  BackgroundLoader* loader_ = nullptr;
  QElapsedTimer loadTimer_;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QByteArray defaultState_;
  bool layoutRestored_ = false;
  bool defaultSizesApplied_ = false;
  Subscription crosshairSubscription_;  // last: ends before the views it updates
};

}  // namespace fivrs
