// The immersive session's recording cameras (vtk_ext/RecordingCameras, the code ImmersiveSession
// captures with) on whatever OpenGL the machine has (llvmpipe here), at the recorder's 640x480,
// on the demo temporal bone loaded through loadDataSource, from the view's default anterior
// camera as the head camera; all medians of the same rounds, the captures interleaved (order
// rotating each round) so machine load hits every one alike:
//   camera_capture_ms                   one full capture: stereo pair (2 shaded renders), the
//                                       segmentation image (flat labels) and the depth image
//                                       (GPU, packed, decoded on the CPU): 4 renders + readbacks
//   camera_stereo_pair_ms               a capture with only the stereo pair on
//   camera_segmentation_depth_ms        a capture with only the segmentation camera on: its
//                                       segmentation and depth images are one option
//                                       (RecordingCameraOptions::segmentation), so they are
//                                       measured together
//   camera_capture_vs_view_frame_ratio  camera_capture_ms / one 640x480 frame of the same scene
//                                       and camera through OffscreenRenderer (the peer, same run)
//   record_camera_cpu_share_10hz_rendered  the recorder's camera writer (io/recording/VisionWriter)
//                                       on frames these cameras rendered of the demo: CPU per
//                                       frame x 10 Hz, one core = 1 (record_cpu_share_10hz has
//                                       the synthetic, full-field frames), vs HDF5's zlib filters
#include <QElapsedTimer>

#include <algorithm>
#include <functional>
#include <optional>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "Benchmark.h"
#include "RenderBench.h"
#include "RecordBench.h"
#include "io/DataSource.h"
#include "vtk_ext/OffscreenRenderer.h"
#include "vtk_ext/RecordingCameras.h"

namespace fivrs::bench {
namespace {

constexpr int kRounds = 9;

double timedMs(const std::function<void()>& work) {
  QElapsedTimer t;
  t.start();
  work();
  return t.nsecsElapsed() / 1e6;
}

struct CameraCosts {
  double capture = 0, stereo = 0, segDepth = 0, view = 0;
  int width = 0, height = 0;
  std::vector<CameraFrame> frames;  // full captures, the head camera turned 3 degrees apart
  QString anatomy, renderer;
  std::string error;
};

QString glRenderer(OffscreenRenderer& r) {
  r.render();
  auto* w = vtkOpenGLRenderWindow::SafeDownCast(r.window());
  const std::string caps = w ? w->ReportCapabilities() : "";
  const std::string key = "OpenGL renderer string:";
  const auto at = caps.find(key);
  if (at == std::string::npos) return "unknown OpenGL renderer";
  const auto end = caps.find('\n', at);
  return QString::fromStdString(caps.substr(at + key.size(), end == std::string::npos ? end : end - at - key.size()))
      .trimmed();
}

const CameraCosts& cameraCosts() {
  static std::optional<CameraCosts> cache;
  if (cache) return *cache;
  CameraCosts res;
  const LoadResult loaded = loadDataSource("demo:temporal-bone");
  if (!loaded.ok()) {
    res.error = "demo:temporal-bone did not load: " + loaded.error;
    cache = res;
    return *cache;
  }
  const std::shared_ptr<const Dataset> dataset = loaded.datasets.front();
  const ImageGeometry& g = dataset->geometry();
  res.anatomy = QString("demo temporal bone (%1x%2x%3, %4 mm voxels, label iso-surfaces, view defaults)")
                    .arg(g.dims[0]).arg(g.dims[1]).arg(g.dims[2]).arg(g.spacing[0], 0, 'g', 3);

  RecordingCameraOptions full, stereoOnly, segOnly;
  stereoOnly.segmentation = false;
  segOnly.stereo = false;
  res.width = full.width;
  res.height = full.height;
  const RenderSettings settings;  // the 3D view's defaults, as the session passes its view's

  // The peer: the workstation's view path at the cameras' size; its camera is the head camera.
  OffscreenRenderer view(res.width, res.height);
  view.setSettings(settings);
  view.setDataset(dataset);
  res.renderer = glRenderer(view);
  vtkCamera* head = view.renderer()->GetActiveCamera();

  // The drill as in a session: a 4 mm burr between the head camera and the anatomy, handle up.
  const Vec3 centre = g.indexToPhysical({0.5 * (g.dims[0] - 1), 0.5 * (g.dims[1] - 1), 0.5 * (g.dims[2] - 1)});
  Vec3 tip;
  for (int a = 0; a < 3; ++a) tip[a] = centre[a] + 0.3 * (head->GetPosition()[a] - centre[a]);
  RecordingCameras capture(full), stereo(stereoOnly), segDepth(segOnly);
  for (RecordingCameras* c : {&capture, &stereo, &segDepth}) {
    c->setDataset(dataset);
    c->setSettings(settings);
    c->setDrill(tip, {0, 0, 1}, 4.0, false, true, false);
  }
  std::vector<std::function<void()>> work = {
      [&] { capture.capture(head, 0.0); },
      [&] { stereo.capture(head, 0.0); },
      [&] { segDepth.capture(head, 0.0); },
      [&] { view.render(); },  // renders and waits for the GPU
  };
  for (auto& w : work) w();  // warm-up: shader compiles per output, uploads, framebuffers
  std::vector<std::vector<double>> ms(work.size());
  for (int round = 0; round < kRounds; ++round)
    for (std::size_t k = 0; k < work.size(); ++k) {
      const std::size_t i = (k + std::size_t(round)) % work.size();
      ms[i].push_back(timedMs(work[i]));
    }
  res.capture = median(ms[0]);
  res.stereo = median(ms[1]);
  res.segDepth = median(ms[2]);
  res.view = median(ms[3]);
  for (int n = 0; n < 6; ++n) {
    head->Azimuth(3.0);
    res.frames.push_back(capture.capture(head, 0.1 * n));
  }
  cache = res;
  return *cache;
}

QString note(const CameraCosts& c, const QString& what) {
  return QString("%1; %2 at %3x%4 on %5 (RecordingCameras as the session uses it, head camera = the view's "
                 "default anterior camera, a 4 mm burr between it and the anatomy); medians of %6 interleaved rounds: full capture %7 ms, stereo pair "
                 "only %8 ms, segmentation + depth only %9 ms, one view frame (OffscreenRenderer::render, no "
                 "readback) %10 ms")
      .arg(what, c.anatomy).arg(c.width).arg(c.height).arg(c.renderer).arg(kRounds)
      .arg(c.capture, 0, 'f', 1).arg(c.stereo, 0, 'f', 1).arg(c.segDepth, 0, 'f', 1).arg(c.view, 0, 'f', 1);
}

Figure figure(const QString& unit, const QString& what, const std::function<double(const CameraCosts&)>& value) {
  Figure f{std::nullopt, unit, "lower", ""};
  if (!haveDisplay(&f)) return f;
  const CameraCosts& c = cameraCosts();
  if (!c.error.empty()) {
    f.note = "not measured: " + QString::fromStdString(c.error);
    return f;
  }
  f.value = value(c);
  f.note = note(c, what);
  return f;
}

Figure captureMs() {
  return figure("ms", "one full capture: stereo pair (2 shaded renders), segmentation (flat labels) and depth "
                      "(GPU, packed, decoded on the CPU): 4 offscreen renders and readbacks",
                [](const CameraCosts& c) { return c.capture; });
}

Figure stereoPairMs() {
  return figure("ms", "a capture with only the stereo pair on (options.segmentation = false): 2 shaded renders "
                      "and readbacks, 24 mm baseline, off-axis eyes converging on the head camera's focus",
                [](const CameraCosts& c) { return c.stereo; });
}

Figure segmentationDepthMs() {
  return figure("ms", "a capture with only the segmentation camera on (options.stereo = false): the flat-label "
                      "image and the packed depth image with its CPU decode, 2 renders and readbacks; one option "
                      "in RecordingCameraOptions, so segmentation and depth are not separated",
                [](const CameraCosts& c) { return c.segDepth; });
}

Figure captureVsViewRatio() {
  Figure f = figure("ratio", "camera_capture_ms / one view frame of the same scene and camera at the same size",
                    [](const CameraCosts& c) { return c.capture / std::max(c.view, 1e-6); });
  return f;
}

Figure renderedFramesCpuShare() {
  Figure f{std::nullopt, "core", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const CameraCosts& c = cameraCosts();
  if (!c.error.empty() || c.frames.empty()) {
    f.note = "not measured: " + QString::fromStdString(c.error.empty() ? "no frames captured" : c.error);
    return f;
  }
  using recording::CameraCompression;
  const record::FrameCost ours = record::frameCostOf(c.frames, recording::kDefaultCameraCompression),
                          zlib = record::frameCostOf(c.frames, CameraCompression::Deflate, true),
                          lz4 = record::frameCostOf(c.frames, CameraCompression::Lz4),
                          raw = record::frameCostOf(c.frames, CameraCompression::None);
  if (ours.cpuMs <= 0) {
    f.note = "not measured: the frames could not be written";
    return f;
  }
  f.value = ours.cpuMs * 10.0 / 1000.0;
  f.note = QString("CPU of the recorder's camera writer (VisionWriter, %12 chunks by H5Dwrite_chunk, the "
                   "recorder's default) per frame x 10 Hz, on %1 full captures (stereo pair, segmentation, depth at "
                   "%2x%3) that RecordingCameras rendered of the %4, the head camera turned 3 degrees between them, "
                   "written back to back: %5 ms and %6 MB per frame; the peer, HDF5's own shuffle + deflate 1 (zlib) "
                   "filters, %7 ms and %8 MB (CPU ratio %9); LZ4 %13 ms, %14 MB; uncompressed %10 ms, %11 MB. Add record_cpu_share_10hz's physics share (~0.02) for a "
                   "whole session. Goal <= 0.10 at 10 Hz.")
               .arg(c.frames.size())
               .arg(c.width)
               .arg(c.height)
               .arg(c.anatomy)
               .arg(ours.cpuMs, 0, 'f', 2)
               .arg(ours.mb, 0, 'f', 3)
               .arg(zlib.cpuMs, 0, 'f', 2)
               .arg(zlib.mb, 0, 'f', 3)
               .arg(ours.cpuMs / std::max(zlib.cpuMs, 1e-6), 0, 'f', 2)
               .arg(raw.cpuMs, 0, 'f', 2)
               .arg(raw.mb, 0, 'f', 3)
               .arg(QString::fromStdString(recording::compressionName(recording::kDefaultCameraCompression)))
               .arg(lz4.cpuMs, 0, 'f', 2)
               .arg(lz4.mb, 0, 'f', 3);
  return f;
}

}  // namespace

const std::vector<CameraFrame>& record::renderedCameraFrames(std::string* why) {
  static const std::vector<CameraFrame> none;
  Figure f;
  if (!haveDisplay(&f)) {
    if (why) *why = f.note.toStdString();
    return none;
  }
  const CameraCosts& c = cameraCosts();
  if (why) *why = c.error.empty() ? "no frames captured" : c.error;
  return c.frames;
}

namespace {

const Register r1("camera_capture_ms", captureMs);
const Register r2("camera_stereo_pair_ms", stereoPairMs);
const Register r3("camera_segmentation_depth_ms", segmentationDepthMs);
const Register r4("camera_capture_vs_view_frame_ratio", captureVsViewRatio);
const Register r5("record_camera_cpu_share_10hz_rendered", renderedFramesCpuShare);

}  // namespace
}  // namespace fivrs::bench
