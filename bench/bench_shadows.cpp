// The key light's shadow in the 3D view's renderer (OffscreenRenderer, llvmpipe here), on the
// real FIVRS anatomy at 512x512 from the default anterior view:
//   shadow_map_frame_ratio       frame with the shadow map (ShadowMapPass: a depth render from the
//                                light + 5x5 PCF lookups) / frame with shadows off
//   shadow_raymarch_frame_ratio  frame with the ray-marched shadow / frame with shadows off
// One renderer per variant, frames interleaved with the order rotating; medians of per-round
// ratios of adjacent frames.
#include <algorithm>
#include <optional>

#include "Benchmark.h"
#include "RenderBench.h"
#include "vtk_ext/OffscreenRenderer.h"
#include "vtk_ext/ShadowMapPass.h"

namespace fivrs::bench {
namespace {

constexpr int kViewport = 512;
constexpr int kRounds = 15;

struct ShadowCosts {
  double off = 0, map = 0, marched = 0, mapRatio = 0, marchedRatio = 0;
  QString dataset;
};

const ShadowCosts& shadowCosts() {
  static std::optional<ShadowCosts> cache;
  if (cache) return *cache;
  ShadowCosts res;
  const auto dataset = realAnatomyOrDemo(&res.dataset);
  std::vector<std::unique_ptr<OffscreenRenderer>> r;
  for (int v = 0; v < 3; ++v) {
    RenderSettings s;  // the view's defaults otherwise (fast smoothing N=3, Phong)
    s.shadows = v != 0;
    s.shadowMethod = v == 2 ? ShadowMethod::RayMarched : ShadowMethod::Map;
    r.push_back(std::make_unique<OffscreenRenderer>(kViewport, kViewport));
    r.back()->setSettings(s);
    r.back()->setDataset(dataset);
    r.back()->render();
    r.back()->render();
  }
  const InterleavedFrames f = interleavedFrames(r, kRounds);
  res.off = f.medianMs[0];
  res.map = f.medianMs[1];
  res.marched = f.medianMs[2];
  res.mapRatio = f.medianRatio[1];
  res.marchedRatio = f.medianRatio[2];
  cache = res;
  return *cache;
}

Figure ratio(bool map) {
  Figure f{std::nullopt, "ratio", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const ShadowCosts& c = shadowCosts();
  f.value = map ? c.mapRatio : c.marchedRatio;
  f.note = QString("frame time at %1x%1 with %2 / with shadows off, on %3 (default view and settings, softness "
                   "0.5); median of %4 per-round ratios of adjacent frames; median frames: off %5 ms, shadow map "
                   "%6 ms (a %8x%8 depth render from the light + 25 PCF taps per shaded pixel), ray-marched %7 ms "
                   "(up to 96 steps towards the light per shaded pixel)")
               .arg(kViewport)
               .arg(map ? "the shadow map" : "the ray-marched shadow")
               .arg(c.dataset)
               .arg(kRounds)
               .arg(c.off, 0, 'f', 1)
               .arg(c.map, 0, 'f', 1)
               .arg(c.marched, 0, 'f', 1)
               .arg(ShadowMapPass::mapSizeFor(kViewport, kViewport));
  return f;
}

const Register r1("shadow_map_frame_ratio", [] { return ratio(true); });
const Register r2("shadow_raymarch_frame_ratio", [] { return ratio(false); });

}  // namespace
}  // namespace fivrs::bench
