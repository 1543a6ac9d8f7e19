#pragma once
// Flat-coloured polydata scenes for the HMD pass tests and benchmark, defined in the head
// camera's frame (camera at the origin looking down -z, +y up, +x right) so their eye-image
// positions follow from StereoRig's geometry alone.
#include <array>
#include <cmath>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace fivrs::test {

// An unlit axis-aligned rectangle facing the camera at depth z (> 0), centre (x, y).
inline vtkActor* addRect(vtkRenderer* ren, double x, double y, double z, double halfW, double halfH,
                         std::array<double, 3> rgb) {
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(x - halfW, y - halfH, -z);
  plane->SetPoint1(x + halfW, y - halfH, -z);
  plane->SetPoint2(x - halfW, y + halfH, -z);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->LightingOff();  // the colour as given, whatever the light
  ren->AddActor(actor);
  return actor;
}

// The head camera of these scenes: at the origin, focal point `distance` ahead.
inline void setHeadCamera(vtkRenderer* ren, double distance, double viewAngle = 30) {
  vtkCamera* c = ren->GetActiveCamera();
  c->SetPosition(0, 0, 0);
  c->SetFocalPoint(0, 0, -distance);
  c->SetViewUp(0, 1, 0);
  c->SetViewAngle(viewAngle);
  c->SetClippingRange(0.25 * distance, 8 * distance);
}

// A white wall at depth `distance` larger than any eye frustum up to 150 degrees, with black
// vertical strips centred on eye-image x positions (0..1 across the head window at that depth,
// which both eyes share) of `stripWidth` eye-image widths. The strips sit 0.5 mm in front.
inline void addStripedWall(vtkRenderer* ren, double distance, double halfWindowW, const std::vector<double>& stripX,
                           double stripWidth) {
  addRect(ren, 0, 0, distance + 0.5, 8 * distance, 8 * distance, {1, 1, 1});
  for (double u : stripX)
    addRect(ren, (2 * u - 1) * halfWindowW, 0, distance, stripWidth * halfWindowW, 8 * distance, {0, 0, 0});
}

}  // namespace fivrs::test
