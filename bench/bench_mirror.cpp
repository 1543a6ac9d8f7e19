// The instructor's live mirror (View3DWidget::captureMirror, InstructorLink): what mirroring at
// 10 Hz costs the session it watches. The demo temporal bone in a 3D view of the session's window
// size, frames rendered the way fivrs-session renders them (render(), the frame done at
// frameRendered); every third frame (10 Hz of a 30 Hz session) also takes the 640-pixel mirror
// copy inside that slot, as InstructorLink does. Rounds of plain and mirrored frames alternate
// so machine load hits both alike.
//   mirror_session_frame_ratio   mean plain frame time / mean frame time with the mirror
//                                (1.0: free; the floor is 0.95)
//   mirror_capture_ms            the copy itself (GPU downscale + 640-wide readback), median
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QTimer>

#include <optional>

#include "Benchmark.h"
#include "RenderBench.h"
#include "io/DemoTemporalBone.h"
#include "widgets/View3DWidget.h"

namespace fivrs::bench {
namespace {

struct MirrorCost {
  double plainMs = 0, mirroredMs = 0, captureMs = 0;
  int width = 0;
};

const MirrorCost& mirrorCost() {
  static std::optional<MirrorCost> cache;
  if (cache) return *cache;
  View3DWidget view;
  view.setRememberSettings(false);
  view.resize(960, 540);
  view.show();
  view.setDataset(makeDemoTemporalBone());
  bool capture = false;
  std::vector<double> captures;
  MirrorCost c;
  QObject::connect(&view, &View3DWidget::frameRendered, &view, [&] {
    if (!capture) return;
    QElapsedTimer t;
    t.start();
    const QImage image = view.captureMirror(640);
    captures.push_back(t.nsecsElapsed() / 1e6);
    c.width = image.width();
  });
  auto frame = [&](bool mirror) {
    capture = mirror;
    QEventLoop loop;
    QObject::connect(&view, &View3DWidget::frameRendered, &loop, &QEventLoop::quit);
    QTimer::singleShot(10000, &loop, &QEventLoop::quit);
    QElapsedTimer t;
    t.start();
    view.render();
    loop.exec();
    capture = false;
    return t.nsecsElapsed() / 1e6;
  };
  for (int i = 0; i < 3; ++i) frame(i == 2);  // warm-up: shaders, uploads, the mirror's framebuffer
  std::vector<double> plain, mirrored;
  for (int round = 0; round < 8; ++round) {
    for (int pass = 0; pass < 2; ++pass) {
      const bool mirror = (round + pass) % 2 == 1;
      for (int n = 0; n < 3; ++n) (mirror ? mirrored : plain).push_back(frame(mirror && n == 0));
    }
  }
  // Means, not medians: a median would hide the one mirrored frame in three.
  double sumPlain = 0, sumMirrored = 0;
  for (double v : plain) sumPlain += v;
  for (double v : mirrored) sumMirrored += v;
  c.plainMs = sumPlain / double(plain.size());
  c.mirroredMs = sumMirrored / double(mirrored.size());
  c.captureMs = median(captures);
  cache = c;
  return *cache;
}

Figure mirrorFrameRatio() {
  Figure f{std::nullopt, "", "higher", ""};
  if (!haveDisplay(&f)) return f;
  const MirrorCost& c = mirrorCost();
  f.value = c.plainMs / std::max(c.mirroredMs, 1e-6);
  f.note = QString("demo temporal bone, 960x540 3D view, frames as fivrs-session renders them; a %1-pixel-wide mirror "
                   "copy every third frame (10 Hz of 30): mean frame %2 ms without, %3 ms with (24 frames each, "
                   "rounds interleaved)")
               .arg(c.width).arg(c.plainMs, 0, 'f', 2).arg(c.mirroredMs, 0, 'f', 2);
  return f;
}

Figure mirrorCaptureMs() {
  Figure f{std::nullopt, "ms", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const MirrorCost& c = mirrorCost();
  f.value = c.captureMs;
  f.note = QString("View3DWidget::captureMirror(640) of a 960x540 frame inside frameRendered: one framebuffer blit "
                   "to %1 pixels wide and its readback, median of 8").arg(c.width);
  return f;
}

const Register r1("mirror_session_frame_ratio", mirrorFrameRatio);
const Register r2("mirror_capture_ms", mirrorCaptureMs);

}  // namespace
}  // namespace fivrs::bench
