// The HMD output (vtk_ext/HmdDistortionPass, the Vive Pro preset) on whatever OpenGL the machine
// has (llvmpipe here), each against its peer measured in the same run, frames interleaved:
//   hmd_distortion_pass_ms      HMD frame minus the plain side-by-side stereo frame (the same two
//                               eye views drawn straight into the window halves) of a cheap
//                               polydata scene at the Vive Pro's 2880x1600: what the eye
//                               framebuffers and the lens warp add
//   hmd_frame_ms, window_frame_ms, hmd_vs_window_frame_ratio
//                               the demo temporal bone through the pass vs the plain mono window
//                               of the same size (Vive Pro size on a GPU, 1260x700 on llvmpipe),
//                               eye field of view = the camera's so the anatomy covers as much
//                               of the frame in both
#include <QElapsedTimer>

#include <algorithm>
#include <cmath>
#include <optional>

#include <vtkCamera.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "Benchmark.h"
#include "RenderBench.h"
#include "io/DemoTemporalBone.h"
#include "vtk_ext/HmdDistortionPass.h"
#include "vtk_ext/HmdTestScene.h"
#include "vtk_ext/OffscreenRenderer.h"

namespace fivrs::bench {
namespace {

HeadsetProfile vivePro() {
  HeadsetProfile p;
  HeadsetProfile::preset("vive-pro", &p);
  return p;
}

bool softwareGl(OffscreenRenderer& r) {
  r.render();
  auto* w = vtkOpenGLRenderWindow::SafeDownCast(r.window());
  const std::string caps = w ? w->ReportCapabilities() : "";
  return caps.find("llvmpipe") != std::string::npos || caps.find("softpipe") != std::string::npos;
}

double timed(OffscreenRenderer& r) {
  QElapsedTimer t;
  t.start();
  r.render();  // waits for the GPU
  return t.nsecsElapsed() / 1e6;
}

// Median frame times of two renderers, frames alternating so machine load hits both alike.
std::pair<double, double> interleaved(OffscreenRenderer& a, OffscreenRenderer& b, int rounds) {
  a.render();  // warm-up: shaders, uploads, framebuffers
  b.render();
  std::vector<double> ta, tb;
  for (int i = 0; i < rounds; ++i) {
    if (i % 2) ta.push_back(timed(a)), tb.push_back(timed(b));
    else tb.push_back(timed(b)), ta.push_back(timed(a));
  }
  return {median(ta), median(tb)};
}

struct PassCost {
  double hmd = 0, stereo = 0;
};

const PassCost& passCost() {
  static std::optional<PassCost> cache;
  if (cache) return *cache;
  const HeadsetProfile p = vivePro();
  const int w = 2 * p.eyeWidth, h = p.eyeHeight;
  const double distance = 300, halfW = distance * std::tan(0.5 * p.verticalFovDeg * M_PI / 180) * p.eyeAspect();
  OffscreenRenderer hmd(w, h), stereo(w, h);
  for (OffscreenRenderer* r : {&hmd, &stereo}) {
    test::addStripedWall(r->renderer(), distance, halfW, {0.2, 0.4, 0.6, 0.8}, 0.01);
    test::setHeadCamera(r->renderer(), distance, p.verticalFovDeg);
  }
  vtkNew<HmdDistortionPass> pass, plain;
  pass->setProfile(p);
  plain->setProfile(p);
  plain->setLensCorrection(false);
  hmd.renderer()->SetPass(pass);
  stereo.renderer()->SetPass(plain);
  const auto [a, b] = interleaved(hmd, stereo, 15);
  hmd.renderer()->SetPass(nullptr);
  stereo.renderer()->SetPass(nullptr);
  cache = PassCost{a, b};
  return *cache;
}

Figure distortionPassMs() {
  Figure f{std::nullopt, "ms", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const PassCost& c = passCost();
  f.value = c.hmd - c.stereo;
  f.note = QString("HMD frame (two 1440x1600 eye framebuffers + lens warp with chromatic correction, Vive Pro "
                   "preset) minus the plain side-by-side stereo frame (same eye views straight into the "
                   "window halves) of a flat polydata wall at 2880x1600: medians of 15 interleaved frames, "
                   "%1 ms vs %2 ms (ratio %3)")
               .arg(c.hmd, 0, 'f', 2).arg(c.stereo, 0, 'f', 2).arg(c.hmd / std::max(c.stereo, 1e-6), 0, 'f', 2);
  return f;
}

struct DemoFrames {
  double hmd = 0, window = 0;
  int width = 0, height = 0;
  bool software = false;
};

const DemoFrames& demoFrames() {
  static std::optional<DemoFrames> cache;
  if (cache) return *cache;
  DemoFrames res;
  HeadsetProfile p = vivePro();
  p.verticalFovDeg = 0;  // the camera's 30 degrees: the anatomy fills as much of each eye as the window
  auto dataset = makeDemoTemporalBone();
  OffscreenRenderer window(64, 64);
  res.software = softwareGl(window);
  // llvmpipe takes seconds per Vive Pro frame of the volume: a smaller window of the same aspect.
  res.width = res.software ? 1260 : 2 * p.eyeWidth;
  res.height = res.software ? 700 : p.eyeHeight;
  window.setSize(res.width, res.height);
  OffscreenRenderer hmd(res.width, res.height);
  window.setDataset(dataset);
  hmd.setDataset(dataset);
  hmd.renderer()->GetActiveCamera()->DeepCopy(window.renderer()->GetActiveCamera());
  vtkNew<HmdDistortionPass> pass;
  pass->setProfile(p);
  pass->setDelegate(hmd.scene().shadowPass());  // as the session's view: a shadow map per eye
  hmd.renderer()->SetPass(pass);
  const auto [a, b] = interleaved(hmd, window, 5);
  hmd.renderer()->SetPass(hmd.scene().shadowPass());
  res.hmd = a;
  res.window = b;
  cache = res;
  return *cache;
}

QString demoNote(const DemoFrames& d) {
  return QString("demo temporal bone (0.2 mm, 200^3, label iso-surfaces, view defaults) at %1x%2%3, same camera; "
                 "medians of 5 interleaved frames: HMD (Vive Pro lens, two %4x%2 eyes, camera's field of view) %5 ms, "
                 "plain window %6 ms")
      .arg(d.width).arg(d.height).arg(d.software ? " (llvmpipe: the Vive Pro's 2880x1600 takes seconds a frame)" : "")
      .arg(d.width / 2).arg(d.hmd, 0, 'f', 1).arg(d.window, 0, 'f', 1);
}

Figure hmdFrameMs() {
  Figure f{std::nullopt, "ms", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const DemoFrames& d = demoFrames();
  f.value = d.hmd;
  f.note = demoNote(d);
  return f;
}

Figure windowFrameMs() {
  Figure f{std::nullopt, "ms", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const DemoFrames& d = demoFrames();
  f.value = d.window;
  f.note = demoNote(d);
  return f;
}

Figure hmdVsWindowRatio() {
  Figure f{std::nullopt, "ratio", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const DemoFrames& d = demoFrames();
  f.value = d.hmd / std::max(d.window, 1e-6);
  f.note = "hmd_frame_ms / window_frame_ms: " + demoNote(d);
  return f;
}

const Register r1("hmd_distortion_pass_ms", distortionPassMs);
const Register r2("hmd_frame_ms", hmdFrameMs);
const Register r3("window_frame_ms", windowFrameMs);
const Register r4("hmd_vs_window_frame_ratio", hmdVsWindowRatio);

}  // namespace
}  // namespace fivrs::bench
