// The 3D view's renderer (vtk_ext/VolumeScene through OffscreenRenderer, the code fivrs-cli
// render and the workstation use), on whatever OpenGL the machine has (llvmpipe here):
//   render_frame_ms_{labels,dvr}_{128,256,512}  frame time at 512x512 on the demo temporal bone
//   smoothing_n3_frame_ratio                    fast smoothing at N=3 / smoothing off (real ear3)
//   smoothing_fivrs_n3_frame_ratio              FIVRS's N^3 method at N=3 / smoothing off
//   carve_upload_ratio_512_vs_256               one 6 mm burr carve update, 512^3 / 256^3
//   carve_update_ms_512, carve_upload_bytes_per_update, carve_vs_full_reupload_ratio_512
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <map>

#include "Benchmark.h"
#include "RenderBench.h"
#include "io/DataSource.h"
#include "io/DemoTemporalBone.h"
#include "vtk_ext/OffscreenRenderer.h"

namespace fivrs::bench {

// The real FIVRS anatomy when it is there, else the demo at a similar size.
std::shared_ptr<const Dataset> realAnatomyOrDemo(QString* name) {
  // ../shared/data beside the project: the build puts this binary in <project>/<build>/bin.
  QStringList roots{qEnvironmentVariable("FIVRS_SHARED_DATA_DIR")};
  const QDir bin(QCoreApplication::applicationDirPath());
  roots << bin.absoluteFilePath("../../../shared/data") << bin.absoluteFilePath("../../shared/data");
  QString adf;
  for (const QString& root : roots)
    if (!root.isEmpty() && QFileInfo::exists(root + "/fivrs-ear3-171/ADF/volume_171.yaml"))
      adf = root + "/fivrs-ear3-171/ADF/volume_171.yaml";
  if (!adf.isEmpty()) {
    const LoadResult r = loadDataSource(adf.toStdString());
    if (r.ok()) {
      *name = "the FIVRS ear3 anatomy (171x171x169 labels)";
      return r.datasets.front();
    }
  }
  *name = "the demo temporal bone at 0.25 mm (160^3; ear3 file not found)";
  return makeDemoTemporalBone({0.25});
}

bool haveDisplay(Figure* f) {
  std::string why;
  if (OffscreenRenderer::displayAvailable(&why)) return true;
  f->note = "not measured: " + QString::fromStdString(why);
  return false;
}

InterleavedFrames interleavedFrames(std::vector<std::unique_ptr<OffscreenRenderer>>& renderers, int rounds) {
  const std::size_t n = renderers.size();
  InterleavedFrames out;
  out.ms.resize(n);
  std::vector<std::vector<double>> ratios(n);
  for (int round = 0; round < rounds; ++round) {
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t v = (std::size_t(round) + k) % n;
      QElapsedTimer timer;
      timer.start();
      renderers[v]->render();
      t[v] = timer.nsecsElapsed() / 1e6;
      out.ms[v].push_back(t[v]);
    }
    for (std::size_t v = 0; v < n; ++v) ratios[v].push_back(t[v] / t[0]);
  }
  for (std::size_t v = 0; v < n; ++v) {
    out.medianMs.push_back(median(out.ms[v]));
    out.medianRatio.push_back(median(ratios[v]));
  }
  return out;
}

namespace {

constexpr int kViewport = 512;

double msSince(const QElapsedTimer& t) { return t.nsecsElapsed() / 1e6; }

// Median frame time of `frames` renders after one untimed warm-up (shader compile, upload).
double frameMs(OffscreenRenderer& r, int frames) {
  r.render();
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    QElapsedTimer t;
    t.start();
    r.render();
    ms.push_back(msSince(t));
  }
  return median(ms);
}

struct SizeResult {
  double labels = 0, dvr = 0;
};

// Both modes per size in one go: generating the 512^3 phantom takes seconds.
const SizeResult& frameTimes(int n) {
  static std::map<int, SizeResult> cache;
  if (auto it = cache.find(n); it != cache.end()) return it->second;
  auto dataset = makeDemoTemporalBone({40.0 / n});
  OffscreenRenderer r(kViewport, kViewport);
  RenderSettings s;  // the view's defaults: fast smoothing N=3, shadows, Phong
  r.setSettings(s);
  r.setDataset(dataset);
  SizeResult res;
  const int frames = n >= 512 ? 3 : 5;
  res.labels = frameMs(r, frames);
  s.mode = RenderMode::Dvr;
  s.preset = "temporal-bone";
  r.setSettings(s);
  res.dvr = frameMs(r, frames);
  return cache[n] = res;
}

Figure frameFigure(int n, bool dvr) {
  Figure f{std::nullopt, "ms", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const SizeResult& r = frameTimes(n);
  f.value = dvr ? r.dvr : r.labels;
  f.note = QString("median frame at %1x%1 of the demo temporal bone at %2^3 (%3 mm voxels), %4, view "
                   "defaults (fast smoothing N=3, shadows on, Phong), sample distance half a voxel")
               .arg(kViewport).arg(n).arg(40.0 / n, 0, 'f', 4)
               .arg(dvr ? "CT volume rendering, temporal-bone preset" : "label iso-surfaces");
  return f;
}

struct SmoothingResult {
  double off = 0, fast = 0, fivrs = 0, fastRatio = 0, fivrsRatio = 0, fastMinRatio = 0, fivrsMinRatio = 0;
  QString dataset;
};

const SmoothingResult& smoothingTimes() {
  static std::optional<SmoothingResult> cache;
  if (cache) return *cache;
  SmoothingResult res;
  const auto dataset = realAnatomyOrDemo(&res.dataset);
  // One renderer per variant, so switching never repacks or re-uploads inside a timed frame;
  // frames interleave so that machine load hits all three alike.
  RenderSettings s;
  s.shadows = false;  // isolate the cost of the normals
  std::vector<std::unique_ptr<OffscreenRenderer>> r;
  for (int v = 0; v < 3; ++v) {
    s.smoothingN = v == 0 ? 0 : 3;
    s.smoothingMethod = v == 2 ? SmoothingMethod::Fivrs : SmoothingMethod::Fast;
    r.push_back(std::make_unique<OffscreenRenderer>(kViewport, kViewport));
    r.back()->setSettings(s);
    r.back()->setDataset(dataset);
    r.back()->render();
    r.back()->render();
  }
  const InterleavedFrames f = interleavedFrames(r, 21);
  res.off = f.medianMs[0];
  res.fast = f.medianMs[1];
  res.fivrs = f.medianMs[2];
  res.fastRatio = f.medianRatio[1];
  res.fivrsRatio = f.medianRatio[2];
  const std::vector<double>* ms = f.ms.data();
  res.fastMinRatio = *std::min_element(ms[1].begin(), ms[1].end()) / *std::min_element(ms[0].begin(), ms[0].end());
  res.fivrsMinRatio = *std::min_element(ms[2].begin(), ms[2].end()) / *std::min_element(ms[0].begin(), ms[0].end());
  cache = res;
  return *cache;
}

Figure smoothingRatio(bool fivrs) {
  Figure f{std::nullopt, "ratio", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const SmoothingResult& r = smoothingTimes();
  f.value = fivrs ? r.fivrsRatio : r.fastRatio;
  f.note = QString("frame time at %1x%1 with %2 smoothing at N=3 / with smoothing off: median of 21 "
                   "per-round ratios of adjacent frames on %3, shadows off; median frames: off %4 ms, "
                   "fast %5 ms, FIVRS N^3 %6 ms; ratio of the fastest frames %7")
               .arg(kViewport).arg(fivrs ? "FIVRS's N^3-gradient" : "the fast (pre-blurred field)")
               .arg(r.dataset).arg(r.off, 0, 'f', 1).arg(r.fast, 0, 'f', 1).arg(r.fivrs, 0, 'f', 1)
               .arg(fivrs ? r.fivrsMinRatio : r.fastMinRatio, 0, 'f', 3);
  return f;
}

// A bone block filling most of an n^3 grid of 0.1 mm voxels; the label map doubles as the image
// (as in FIVRS's own files), which keeps 512^3 within memory.
std::shared_ptr<Dataset> carveDataset(int n) {
  ImageGeometry g;
  g.dims = {n, n, n};
  g.spacing = {0.1, 0.1, 0.1};
  auto d = std::make_shared<Dataset>();
  d->id = d->name = "carve-bench";
  d->modality = "SEG";
  d->segmentation = std::make_shared<Segmentation>(g, 1);
  uint8_t* lab = d->segmentation->layer(0).data<uint8_t>();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        lab[g.linearIndex(i, j, k)] = (i > n / 16 && j > n / 16 && k > n / 16 && i < n - n / 16 &&
                                       j < n - n / 16 && k < n - n / 16) ? 1 : 0;
  Segment bone;
  bone.name = "Bone";
  bone.color = {1.0, 0.98, 0.86};
  d->segmentation->segments() = {bone};
  d->image = std::make_shared<Volume>(d->segmentation->layer(0));
  d->occupancy = std::make_shared<Volume>(g, ScalarType::UInt8);
  std::fill(d->occupancy->bytes().begin(), d->occupancy->bytes().end(), uint8_t(255));
  return d;
}

// Removes a burr-sized sphere (fractional rim, as the drilling model leaves) and returns its box.
VoxelBox carve(Dataset& d, const Vec3& centreIdx, double radiusVox) {
  const ImageGeometry& g = d.geometry();
  uint8_t* occ = d.occupancy->data<uint8_t>();
  VoxelBox box;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = std::max(0, int(std::floor(centreIdx[a] - radiusVox - 1)));
    box.hi[a] = std::min(g.dims[a] - 1, int(std::ceil(centreIdx[a] + radiusVox + 1)));
  }
  for (int k = box.lo[2]; k <= box.hi[2]; ++k)
    for (int j = box.lo[1]; j <= box.hi[1]; ++j)
      for (int i = box.lo[0]; i <= box.hi[0]; ++i) {
        const double r = std::sqrt((i - centreIdx[0]) * (i - centreIdx[0]) + (j - centreIdx[1]) * (j - centreIdx[1]) +
                                   (k - centreIdx[2]) * (k - centreIdx[2]));
        uint8_t& o = occ[g.linearIndex(i, j, k)];
        o = std::min<uint8_t>(o, uint8_t(std::lround(255 * std::clamp(r - radiusVox + 0.5, 0.0, 1.0))));
      }
  return box;
}

struct CarveResult {
  double updateMs = 0, minMs = 0, fullMs = 0;
  std::uint64_t bytes = 0, partial = 0, full = 0, fallbacks = 0;
};

// One drilling stroke near the middle of an n^3 block: each update is a fresh box of bone.
Vec3 strokePoint(int n, int step) {
  return {n / 2.0 - 60 + 2.5 * step, n / 2.0 + 10 * std::sin(step * 0.5), n / 2.0 - 30 + 1.2 * step};
}

struct CarveRig {
  std::shared_ptr<Dataset> dataset;
  std::unique_ptr<OffscreenRenderer> renderer;
  std::vector<double> ms;
};

// Times one carve update: CPU repack of the box (field, blur, labels), glTexSubImage3D of it, and
// glFinish, i.e. what a drill tick costs the renderer. The occupancy write is the simulator's.
double timeUpdate(CarveRig& rig, const Vec3& centre, double radius) {
  const VoxelBox box = carve(*rig.dataset, centre, radius);
  rig.renderer->makeCurrent();
  QElapsedTimer t;
  t.start();
  rig.renderer->scene().updateVoxels(box);
  rig.renderer->scene().flushUploads();
  rig.renderer->finish();
  return msSince(t);
}

const std::map<int, CarveResult>& carveResults() {
  static std::map<int, CarveResult> cache;
  if (!cache.empty()) return cache;
  const double radius = 3.0 / 0.1;  // 6 mm burr at 0.1 mm voxels
  std::map<int, CarveRig> rigs;
  for (int n : {256, 512}) {
    CarveRig& rig = rigs[n];
    rig.dataset = carveDataset(n);
    rig.renderer = std::make_unique<OffscreenRenderer>(64, 64);  // viewport does not matter here
    rig.renderer->setSettings(RenderSettings{});
    rig.renderer->setDataset(rig.dataset);
    rig.renderer->render();  // the one whole upload
    rig.renderer->scene().uploader().resetStats();
  }
  // Interleaved, so that load from other processes hits both sizes alike.
  constexpr int kSteps = 40;
  for (int step = 0; step < kSteps; ++step)
    for (int n : {256, 512}) rigs[n].ms.push_back(timeUpdate(rigs[n], strokePoint(n, step), radius));
  for (auto& [n, rig] : rigs) {
    CarveResult res;
    res.updateMs = median(rig.ms);
    res.minMs = *std::min_element(rig.ms.begin(), rig.ms.end());
    VolumeScene& scene = rig.renderer->scene();
    const UploadStats& st = scene.uploader().stats();
    res.bytes = st.partialUploads ? st.partialBytes / st.partialUploads : 0;
    res.partial = st.partialUploads;
    res.fallbacks = st.fallbacks;
    rig.renderer->render();
    res.full = scene.uploader().stats().fullUploads;
    // VTK's own path for the same change: Modified() and a whole re-upload inside the next frame.
    std::vector<double> full;
    for (int i = 0; i < 3; ++i) {
      QElapsedTimer plain;
      plain.start();
      rig.renderer->render();
      const double frame = msSince(plain);
      scene.uploader().setForceFallback(true);
      scene.updateVoxels(carve(*rig.dataset, {n / 2.0, n / 2.0, n / 2.0 + 30 + i}, radius));
      rig.renderer->makeCurrent();
      scene.flushUploads();  // takes the fallback: Modified(), so the next frame uploads it all
      QElapsedTimer t;
      t.start();
      rig.renderer->render();
      full.push_back(std::max(0.0, msSince(t) - frame));
      scene.uploader().setForceFallback(false);
    }
    res.fullMs = median(full);
    cache[n] = res;
  }
  return cache;
}

QString carveNote(const CarveResult& r256, const CarveResult& r512) {
  return QString("one carve update (6 mm burr, 0.1 mm voxels, fast smoothing N=3): CPU repack of the "
                 "box + glTexSubImage3D of it + glFinish, median of 40 along a stroke, the two sizes "
                 "interleaved; 512^3 %1 ms (min %2), 256^3 %3 ms (min %4); %5 partial uploads, %6 "
                 "fallbacks, %7 whole uploads during carving at 512^3; VTK's own whole re-upload "
                 "(Modified()) of 512^3 costs %8 ms")
      .arg(r512.updateMs, 0, 'f', 2).arg(r512.minMs, 0, 'f', 2).arg(r256.updateMs, 0, 'f', 2)
      .arg(r256.minMs, 0, 'f', 2).arg(r512.partial).arg(r512.fallbacks).arg(r512.full)
      .arg(r512.fullMs, 0, 'f', 0);
}

Figure carveRatio() {
  Figure f{std::nullopt, "ratio", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const auto& c = carveResults();
  f.value = c.at(512).updateMs / c.at(256).updateMs;
  f.note = carveNote(c.at(256), c.at(512));
  return f;
}

Figure carveMs() {
  Figure f{std::nullopt, "ms", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const auto& c = carveResults();
  f.value = c.at(512).updateMs;
  f.note = carveNote(c.at(256), c.at(512));
  return f;
}

Figure carveBytes() {
  Figure f{std::nullopt, "bytes", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const auto& c = carveResults();
  f.value = double(c.at(512).bytes);
  f.note = QString("bytes uploaded per carve update at 512^3 (256^3: %1); the whole 512^3 texture is %2 bytes")
               .arg(c.at(256).bytes).arg(512.0 * 512 * 512 * 4, 0, 'f', 0);
  return f;
}

Figure carveVsFull() {
  Figure f{std::nullopt, "ratio", "lower", ""};
  if (!haveDisplay(&f)) return f;
  const auto& c = carveResults();
  f.value = c.at(512).updateMs / std::max(c.at(512).fullMs, 1e-3);
  f.note = "partial carve update / VTK's own whole re-upload after Modified() (the peer), both at 512^3; " +
           carveNote(c.at(256), c.at(512));
  return f;
}

const Register r1("render_frame_ms_labels_128", [] { return frameFigure(128, false); });
const Register r2("render_frame_ms_labels_256", [] { return frameFigure(256, false); });
const Register r3("render_frame_ms_labels_512", [] { return frameFigure(512, false); });
const Register r4("render_frame_ms_dvr_128", [] { return frameFigure(128, true); });
const Register r5("render_frame_ms_dvr_256", [] { return frameFigure(256, true); });
const Register r6("render_frame_ms_dvr_512", [] { return frameFigure(512, true); });
const Register r7("smoothing_n3_frame_ratio", [] { return smoothingRatio(false); });
const Register r8("smoothing_fivrs_n3_frame_ratio", [] { return smoothingRatio(true); });
const Register r9("carve_upload_ratio_512_vs_256", carveRatio);
const Register r10("carve_update_ms_512", carveMs);
const Register r11("carve_upload_bytes_per_update", carveBytes);
const Register r12("carve_vs_full_reupload_ratio_512", carveVsFull);

}  // namespace
}  // namespace fivrs::bench
