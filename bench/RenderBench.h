#pragma once
// What the rendering benchmarks share (bench_render.cpp, bench_shadows.cpp, bench_cameras.cpp,
// bench_hmd.cpp).
#include <QString>

#include <memory>
#include <vector>

#include "Benchmark.h"
#include "core/Dataset.h"
#include "vtk_ext/OffscreenRenderer.h"

namespace fivrs::bench {

// True when an X display can be opened; otherwise false with f->note saying why not measured.
bool haveDisplay(Figure* f);

// The real FIVRS anatomy (../shared/data/fivrs-ear3-171) when it is there, else the demo at a
// similar size; *name says which.
std::shared_ptr<const Dataset> realAnatomyOrDemo(QString* name);

// Frame times of several renderers (variants of one scene), `rounds` rounds of one frame each, the
// order rotating each round so that no variant always runs first. Frames of one round are adjacent
// in time, so their ratios cancel slow changes of machine load: medianRatio[v] is the median of the
// per-round ratios frame(v) / frame(0).
struct InterleavedFrames {
  std::vector<std::vector<double>> ms;  // per variant, every frame
  std::vector<double> medianMs, medianRatio;
};
InterleavedFrames interleavedFrames(std::vector<std::unique_ptr<OffscreenRenderer>>& renderers, int rounds);

}  // namespace fivrs::bench
