#pragma once
// Renders a VolumeScene without a widget: fivrs-cli render and fivrs-bench draw through the same
// scene code (camera, background, shaders) as the workstation's 3D view. Debian's VTK is built for
// GLX only, so this still needs an X display (xvfb-run in tests and scripts).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "render/RenderSettings.h"
#include "VolumeScene.h"

class vtkRenderWindow;
class vtkRenderer;

namespace fivrs {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // rows top to bottom, 3 bytes per pixel
  std::uint8_t at(int x, int y, int c) const { return rgb[(std::size_t(y) * width + x) * 3 + c]; }
};

class OffscreenRenderer {
 public:
  // False (with a reason) when no X display can be opened; VTK would abort the process.
  static bool displayAvailable(std::string* why);

  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  VolumeScene& scene() { return *scene_; }
  vtkRenderer* renderer() const;
  vtkRenderWindow* window() const;

  // Shows a data set with the camera reset to the default anterior view.
  void setDataset(std::shared_ptr<const Dataset> dataset);
  void setSettings(const RenderSettings& settings);
  void setSize(int width, int height);

  // Renders one frame and waits for the GPU (so timing a call times the frame).
  void render();
  // Renders and reads the frame back.
  RgbImage grab();
  // Renders and reads the depth buffer back: width x height window depths in [0, 1] (1: nothing
  // drawn), rows top to bottom like grab().
  std::vector<float> grabDepthBuffer();
  // Renders and writes a PNG; false with *error on failure.
  bool writePng(const std::string& path, std::string* error);
  // Makes the window's GL context current (for uploads outside a render) and waits for the GPU.
  void makeCurrent();
  void finish();

 private:
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  std::unique_ptr<VolumeScene> scene_;
};

}  // namespace fivrs
