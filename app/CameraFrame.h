#pragma once
// The camera's frame (x right, y up, z towards the viewer) as a quaternion in LPS, so the
// keyboard and SpaceMouse move the drill the way the 3D view looks.
#include "sim/Pose.h"

class vtkCamera;

namespace fivrs {

sim::Quat cameraFrame(vtkCamera* camera);

}  // namespace fivrs
