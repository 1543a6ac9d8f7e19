#pragma once
// The heads-up display of the immersive session: burr and speed (top left), the recording
// indicator (top right), critical-structure warnings (bottom, red) and status lines such as the
// eye tracker's. 2D text actors in the scene's renderer, so the HMD pass draws them in both eyes
// and distorts them with the rest of the picture.
#include <QString>

#include <vtkSmartPointer.h>

class vtkRenderer;
class vtkTextActor;

namespace fivrs::session {

struct HudState {
  QString burr;           // "4 mm cutting"
  double speed = 0.0;     // pedal or default speed, 0..1
  bool drillOn = false;
  bool recording = false;
  double recordingS = 0.0;
  QString warning;        // empty: none
  QString status;         // eye tracker, device loss...; empty: none
  QString nearest;        // the nearest critical structure; empty: none known
  double nearestMm = 0.0; // burr surface to it
  QString instructor;     // the instructor's message; empty: none
};

// The text of each HUD corner (what the actors show; tests read it without rendering).
struct HudText {
  QString topLeft, topRight, bottom, status;
  QString distance;                    // top centre: the nearest critical structure and its distance
  QString instructor;                  // below it: "Instructor: ..."
  double distanceRgb[3] = {1, 1, 1};   // its colour (render/CriticalDistanceRamp.h)
};
HudText hudText(const HudState& state);

class SessionHud {
 public:
  // Adds the actors to the renderer. `scale` sizes the text for the output; `inset` (fraction of
  // the view) keeps it off the edges: in an HMD the outer part of each eye image is blurred by
  // the lens, so the HUD sits inside its sharp centre.
  explicit SessionHud(vtkRenderer* renderer, double scale = 1.0, double inset = 0.02);
  ~SessionHud();
  void update(const HudState& state);
  const HudText& text() const { return text_; }

 private:
  vtkSmartPointer<vtkTextActor> topLeft_, topRight_, bottom_, status_, distance_, instructor_;
  HudText text_;
};

}  // namespace fivrs::session
