#pragma once
// Where the session is shown: a desktop window, or the HMD output (frameless at the headset
// panel's size on the chosen screen, both eyes side by side, lens pre-distortion and chromatic
// aberration correction by the 3D view's HMD pass). Both hold the same 3D view.
#include <QImage>
#include <QObject>
#include <memory>

#include "SessionOptions.h"
#include "render/HeadsetProfile.h"

class QScreen;
class QWidget;

namespace fivrs {
class View3DWidget;
}

namespace fivrs::session {

class SessionOutput : public QObject {
  Q_OBJECT
 public:
  // Opens and shows the output. Nothing, with *error saying what to fix, for an unknown screen
  // or a headset profile that cannot be read.
  static std::unique_ptr<SessionOutput> open(const SessionOptions& options, QString* error);
  ~SessionOutput() override;

  View3DWidget* view() const { return view_; }
  QWidget* window() const { return window_.get(); }
  // HUD text size relative to a desktop window's.
  double hudScale() const { return hudScale_; }
  double hudInset() const { return hudInset_; }
  // The view one eye (or the window) shows: vertical field of view and width / height; the
  // eye tracker's calibration targets are placed in it.
  void viewFrustum(double* verticalFovDeg, double* aspect) const;
  bool hmd() const { return hmd_; }
  const HeadsetProfile& profile() const { return profile_; }
  // What the user should know about the output (a screen that is not the headset's); "" if none.
  const QString& note() const { return note_; }
  // The camera moved to a new anatomy view: the stereo base follows the viewing distance.
  void onCameraReset();
  // The frame as presented (HMD: the whole side-by-side, distorted frame).
  QImage grabFrame();

 signals:
  // The user closed the window.
  void closed();

 private:
  SessionOutput() = default;
  bool openHmd(const SessionOptions& options, QScreen* screen, QString* error);
  void applyHeadset();
  bool eventFilter(QObject* watched, QEvent* event) override;

  std::unique_ptr<QWidget> window_;
  View3DWidget* view_ = nullptr;
  double hudScale_ = 1.0;
  double hudInset_ = 0.02;
  bool hmd_ = false;
  HeadsetProfile profile_;
  QString note_;
};

}  // namespace fivrs::session
