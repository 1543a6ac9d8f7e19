#pragma once
// The Recordings dock: opens a recorded session and replays it in the workstation's views. The
// session's anatomy is added to the Document as its own data set, carved to the replay time
// (only the touched box is re-uploaded), and the 3D view shows the drill where it was. A timeline
// with play / pause / scrub / speed, a force plot and the event list drive the time.
#include <QString>
#include <QStringList>
#include <QWidget>
#include <functional>
#include <memory>

#include "core/Dataset.h"

class QComboBox;
class QLabel;
class QListWidget;
class QListWidgetItem;
class QPushButton;
class QSlider;

namespace fivrs {
namespace recording {
struct Recording;
}

class Document;
class ForcePlot;
class ReplayModel;
class View3DWidget;

class RecordingsDock : public QWidget {
  Q_OBJECT
 public:
  // Both must outlive the dock (MainWindow owns all three).
  RecordingsDock(Document* document, View3DWidget* view3D, QWidget* parent = nullptr);
  ~RecordingsDock() override;

  // Opens a session: `path` is a recording folder or one of its .h5 files. When a folder holds
  // several sessions and sessionId is empty the session chooser asks; when the anatomy is not
  // given, not open already and not next to the recording, the anatomy chooser asks. Replaces
  // the previous replay (its data set is closed). False with lastError() (which names the path)
  // when it failed; false with an empty lastError() when the user cancelled.
  bool openRecording(const QString& path, const QString& sessionId = {}, const QString& anatomyPath = {});
  QString lastError() const { return lastError_; }

  // Asked for one of `sessions` found in `folder`; "" cancels. Default: a list dialog.
  using SessionChooser = std::function<QString(const QString& folder, const QStringList& sessions)>;
  // Asked for the anatomy file when it was not found (`why` says what was tried); "" cancels.
  // Default: a file dialog.
  using AnatomyChooser = std::function<QString(const QString& anatomyName, const QString& why)>;
  void setSessionChooser(SessionChooser chooser) { chooseSession_ = std::move(chooser); }
  void setAnatomyChooser(AnatomyChooser chooser) { chooseAnatomy_ = std::move(chooser); }

  ReplayModel* model() const { return model_; }
  // Adds the removed-volume view (core/RemovedVolume.h) of the replay at its current time as a data
  // set of its own and shows it: what was drilled away, coloured by segment. False without a replay.
  bool showRemovedVolume();
  QPushButton* removedVolumeButton() const { return removedButton_; }
  // True while the replayed data set is the Document's active one (the replay then drives the
  // views and the drill in the 3D view).
  bool replayShown() const;

  // For tests and the screenshot.
  QSlider* timeline() const { return timeline_; }
  QLabel* timeLabel() const { return timeLabel_; }
  QLabel* infoLabel() const { return infoLabel_; }
  QLabel* stateLabel() const { return stateLabel_; }
  QPushButton* playButton() const { return playButton_; }
  QComboBox* speedCombo() const { return speedCombo_; }
  QListWidget* eventList() const { return events_; }
  ForcePlot* forcePlot() const { return forcePlot_; }

 public slots:
  // The "Open recording..." menu: a file dialog for an .h5 file or a folder.
  void openFileWithDialog();
  void openFolderWithDialog();

 signals:
  // A line for the status bar ("Replaying ...", or what went wrong).
  void statusMessage(const QString& text);
  // The replay's warning at the replay time ("Replay: near Facial nerve"; "" when none or the
  // replay is not shown), set on the 3D view already; MainWindow may show it on the slices too.
  void warningChanged(const QString& text);

 private:
  void buildUi();
  void openInteractively(const QString& path);
  void fail(const QString& message);
  // RecordingsDockOpen.cpp: the anatomy a recording was made on; null when the user cancelled.
  // Throws std::runtime_error saying what was tried.
  std::shared_ptr<const Dataset> findAnatomy(const recording::Recording& rec, const QString& anatomyPath);
  void onRecordingChanged();
  void onTimeChanged(double t);
  void onDatasetsChanged();
  void updateDrill();
  void updateEventColours(double t);
  void onEventClicked(QListWidgetItem* item);

  Document* document_;
  View3DWidget* view3D_;
  ReplayModel* model_;
  SessionChooser chooseSession_;
  AnatomyChooser chooseAnatomy_;
  QString lastError_;
  QString sourcePath_;         // what was opened, for the info line's tooltip
  bool attached_ = false;      // the replayed data set is in the Document (closing it ends the replay)
  bool drillShown_ = false;    // the replay put the drill (and maybe a warning) in the 3D view
  QString overlayShown_;       // the overlay text the replay set, cleared only if still ours
  std::size_t eventsDone_ = std::size_t(-1);  // events at or before the time, as coloured
  bool resumeAfterScrub_ = false;

  QPushButton* openButton_ = nullptr;
  QLabel* infoLabel_ = nullptr;
  QLabel* warningsLabel_ = nullptr;
  QLabel* errorLabel_ = nullptr;
  QSlider* timeline_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QLabel* stateLabel_ = nullptr;
  QPushButton* playButton_ = nullptr;
  QPushButton* removedButton_ = nullptr;
  QComboBox* speedCombo_ = nullptr;
  ForcePlot* forcePlot_ = nullptr;
  QListWidget* events_ = nullptr;
};

}  // namespace fivrs
