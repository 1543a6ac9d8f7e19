#pragma once
// The camera's frame (x right, y up, z towards the viewer) as a quaternion in LPS, so the
// keyboard and SpaceMouse move the drill the way the 3D view looks; and the drill drawn in a view.
#include "sim/streams/Pose.h"

class vtkCamera;

namespace fivrs {

sim::Quat cameraFrame(vtkCamera* camera);

class DrillSession;
class RecordingCameras;
class View3DWidget;
// Draws the session's drill in the view and makes the devices move it the way the view looks.
void showDrillIn(View3DWidget* view, DrillSession* session);
// Draws it in the recording cameras' images.
void showDrillIn(RecordingCameras* cameras, DrillSession* session);

}  // namespace fivrs
