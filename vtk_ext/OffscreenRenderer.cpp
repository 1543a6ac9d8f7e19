#include "OffscreenRenderer.h"

#include <cstdlib>
#include <fstream>

#include <X11/Xlib.h>

#include <vtk_glew.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkWindowToImageFilter.h>

namespace fivrs {

bool OffscreenRenderer::displayAvailable(std::string* why) {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) {
    if (why) *why = "no X display (DISPLAY is not set); run under xvfb-run -a";
    return false;
  }
  // The probe connection stays open for the life of the process: closing it would make a
  // fresh X server (xvfb-run) see its last client leave and reset, and VTK's own connection,
  // opened a moment later, would then fail ("bad X server connection").
  static Display* probe = XOpenDisplay(name);
  if (!probe) {
    if (why) *why = std::string("cannot open X display '") + name + "'; run under xvfb-run -a";
    return false;
  }
  return true;
}

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : window_(vtkSmartPointer<vtkRenderWindow>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      scene_(std::make_unique<VolumeScene>()) {
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(0);  // like the view: reproducible pixels
  window_->SetSize(width, height);
  window_->AddRenderer(renderer_);
  renderer_->AddVolume(scene_->volume());
  renderer_->SetPass(scene_->shadowPass());
  VolumeScene::applyBackground(renderer_, scene_->settings().background);
  scene_->resetCamera(renderer_);
}

OffscreenRenderer::~OffscreenRenderer() {
  renderer_->RemoveVolume(scene_->volume());
  // Free GL objects while the window's context still exists.
  window_->Finalize();
}

vtkRenderer* OffscreenRenderer::renderer() const { return renderer_; }
vtkRenderWindow* OffscreenRenderer::window() const { return window_; }

void OffscreenRenderer::setDataset(std::shared_ptr<const Dataset> dataset) {
  scene_->setDataset(std::move(dataset));
  scene_->resetCamera(renderer_);
}

void OffscreenRenderer::setSettings(const RenderSettings& settings) {
  scene_->setSettings(settings);
  VolumeScene::applyBackground(renderer_, settings.background);
}

void OffscreenRenderer::setSize(int width, int height) { window_->SetSize(width, height); }

void OffscreenRenderer::render() {
  const auto b = scene_->bounds();
  if (b[0] <= b[1]) renderer_->ResetCameraClippingRange(b[0], b[1], b[2], b[3], b[4], b[5]);
  window_->Render();
  finish();
}

void OffscreenRenderer::makeCurrent() { window_->MakeCurrent(); }

void OffscreenRenderer::finish() {
  window_->MakeCurrent();
  glFinish();
}

namespace {
// The window's back buffer (colour or depth) as rows top to bottom, `channels` values per pixel.
template <typename T>
std::vector<T> readRowsTopDown(vtkRenderWindow* window, bool depth, int channels, int* width, int* height) {
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  if (depth) capture->SetInputBufferTypeToZBuffer();
  else capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff();
  capture->Update();
  vtkImageData* img = capture->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  *width = dims[0];
  *height = dims[1];
  const std::size_t row = std::size_t(dims[0]) * channels;
  std::vector<T> out(row * dims[1]);
  const auto* src = static_cast<const T*>(img->GetScalarPointer());
  // VTK's rows run bottom to top.
  for (int y = 0; y < dims[1]; ++y)
    std::copy(src + std::size_t(dims[1] - 1 - y) * row, src + std::size_t(dims[1] - y) * row,
              out.begin() + std::ptrdiff_t(std::size_t(y) * row));
  return out;
}
}  // namespace

RgbImage OffscreenRenderer::grab() {
  render();
  RgbImage out;
  out.rgb = readRowsTopDown<std::uint8_t>(window_, false, 3, &out.width, &out.height);
  return out;
}

std::vector<float> OffscreenRenderer::grabDepthBuffer() {
  render();
  int w = 0, h = 0;
  return readRowsTopDown<float>(window_, true, 1, &w, &h);
}

bool OffscreenRenderer::writePng(const std::string& path, std::string* error) {
  const RgbImage frame = grab();
  {
    // vtkPNGWriter only logs a failure: find out first whether the file can be written.
    std::ofstream probe(path, std::ios::binary | std::ios::app);
    if (!probe) {
      if (error) *error = "cannot write '" + path + "'; check that the folder exists and is writable";
      return false;
    }
  }
  vtkNew<vtkImageData> img;
  img->SetDimensions(frame.width, frame.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<std::uint8_t*>(img->GetScalarPointer());
  for (int y = 0; y < frame.height; ++y)
    std::copy(frame.rgb.begin() + std::size_t(frame.height - 1 - y) * frame.width * 3,
              frame.rgb.begin() + std::size_t(frame.height - y) * frame.width * 3,
              dst + std::size_t(y) * frame.width * 3);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(img);
  writer->Write();
  if (writer->GetErrorCode() != 0) {
    if (error) *error = "writing '" + path + "' failed; check the disk space and permissions";
    return false;
  }
  return true;
}

}  // namespace fivrs
