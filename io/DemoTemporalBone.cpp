#include "DemoTemporalBone.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>
#include <thread>
#include <vector>

#include "demo/TemporalBoneAnatomy.h"

// Design: the anatomy is a list of paint operations in patient LPS millimetres (a right ear, so
// lateral is -x, anterior -y, superior +z), each a union of simple primitives with signed distance
// functions. Operations are applied in order (later structures overwrite earlier ones, as one label
// layer requires), each only inside its primitives' bounding boxes, brick by brick, so generation
// costs O(voxels + primitive volume) rather than O(voxels x primitives). The CT value blends over
// one voxel outside each surface (partial volume) while labels stay crisp, which makes the image
// window like a real CT without touching the label statistics.

namespace fivrs {

namespace {

constexpr double kCubeMm = 40.0;
constexpr const char* kDemoName = "temporal-bone";

using namespace demo;  // the primitives and the anatomy (io/demo/)

// Rasterization. The cube grid is isotropic: coordinate = origin + index * spacing on each axis.
struct Grid {
  int n = 0;
  double s = 0.2, o = 0.0;
  double pos(int i) const { return o + s * i; }
  // Index range whose voxel centres lie in [lo, hi] (empty when first > last).
  void range(double lo, double hi, int* first, int* last) const {
    *first = std::max(0, static_cast<int>(std::ceil((lo - o) / s)));
    *last = std::min(n - 1, static_cast<int>(std::floor((hi - o) / s)));
  }
};

struct Target {
  int16_t* hu;
  uint8_t* label;
  std::size_t index(int i, int j, int k, int n) const {
    return (static_cast<std::size_t>(k) * n + j) * n + i;
  }
};

// Rounds half away from zero like std::lround, without the library call (it runs per voxel).
int16_t toHu(double v) {
  v = std::clamp(v, -1024.0, 3071.0);
  return static_cast<int16_t>(static_cast<int>(v + (v >= 0 ? 0.5 : -0.5)));
}

// Inside: label and CT value. Up to one voxel outside: CT blends toward the value (partial
// volume), the label stays.
inline void paint(Target t, std::size_t v, double d, double s, uint8_t label, double hu) {
  if (d <= 0) {
    t.label[v] = label;
    t.hu[v] = toHu(hu);
  } else if (d < s) {
    const double f = 1.0 - d / s;
    t.hu[v] = toHu(t.hu[v] + f * (hu - t.hu[v]));
  }
}

// Per-axis sine tables: a product of sines with bone-trabecula periods gives a spongy texture for a
// few multiplications per voxel.
struct Texture {
  std::vector<double> a[3], b[3];
  explicit Texture(const Grid& g) {
    const double kTwoPi = 6.283185307179586;
    const double pa[3] = {1.9, 1.6, 2.3}, pb[3] = {1.1, 1.35, 0.95};
    for (int ax = 0; ax < 3; ++ax) {
      a[ax].resize(g.n), b[ax].resize(g.n);
      for (int i = 0; i < g.n; ++i) {
        a[ax][i] = std::sin(kTwoPi * g.pos(i) / pa[ax] + 0.7 * ax);
        b[ax][i] = std::sin(kTwoPi * g.pos(i) / pb[ax] + 1.3 * ax + 0.4);
      }
    }
  }
};

// Soft tissue (air lateral to the skin) and the bone block with its cortex.
void basePass(const Grid& g, const Texture& tex, int k0, int k1, Target t) {
  std::vector<double> terms[6], skinHu(g.n);
  for (int a = 0; a < 3; ++a) {
    terms[a].resize(g.n), terms[a + 3].resize(g.n);
    for (int i = 0; i < g.n; ++i)
      terms[a][i] = boxTerm(a, g.pos(i)), terms[a + 3][i] = tipTerm(a, g.pos(i));
  }
  for (int i = 0; i < g.n; ++i)
    skinHu[i] = kAir + std::clamp((g.pos(i) - kSkinX) / g.s + 0.5, 0.0, 1.0) * (kSoft - kAir);
  for (int k = k0; k < k1; ++k)
    for (int j = 0; j < g.n; ++j) {
      const double ta = tex.a[1][j] * tex.a[2][k], tb = 0.6 * tex.b[1][j] * tex.b[2][k];
      const std::size_t row = t.index(0, j, k, g.n);
      for (int i = 0; i < g.n; ++i) {
        double hu = skinHu[i];
        uint8_t label = kEmpty;
        const double b = boneSdfFromTerms(terms[0][i], terms[1][j], terms[2][k], terms[3][i],
                                          terms[4][j], terms[5][k]);
        if (b <= 0) {
          // Cortex ~1600 HU at the surface, trabecular ~800 HU a few mm in, with texture inside.
          const double depth = -b, c = depth / 0.8;
          hu = 780.0 + 820.0 / (1.0 + c * c) +
               110.0 * std::min(depth, 1.0) * (tex.a[0][i] * ta + tex.b[0][i] * tb);
          label = kBone;
        } else if (b < g.s) {
          hu += (1.0 - b / g.s) * (1600.0 - hu);
        }
        t.label[row + i] = label;
        t.hu[row + i] = toHu(hu);
      }
    }
}

// One operation over the k-slab [k0, k1). Bricks start at the operation's own first index, not the
// slab's, and candidates are culled with the whole brick: the result never depends on slabs.
void applyOp(const Op& op, const Grid& g, int k0, int k1, Target t) {
  constexpr int kBrick = 8;
  const double fr = g.s;  // partial-volume fringe
  int i0, i1, j0, j1, q0, q1;
  g.range(op.lo.x - fr, op.hi.x + fr, &i0, &i1);
  g.range(op.lo.y - fr, op.hi.y + fr, &j0, &j1);
  g.range(op.lo.z - fr, op.hi.z + fr, &q0, &q1);
  std::vector<const Prim*> cand;
  for (int kb = q0; kb <= q1; kb += kBrick) {
    const int ke = std::min(kb + kBrick - 1, q1);
    if (ke < k0 || kb >= k1) continue;
    for (int jb = j0; jb <= j1; jb += kBrick) {
      const int je = std::min(jb + kBrick - 1, j1);
      for (int ib = i0; ib <= i1; ib += kBrick) {
        const int ie = std::min(ib + kBrick - 1, i1);
        const P3 blo{g.pos(ib), g.pos(jb), g.pos(kb)}, bhi{g.pos(ie), g.pos(je), g.pos(ke)};
        // Cull with the distance at the brick centre: the distances are (nearly) 1-Lipschitz, so a
        // primitive farther than the half diagonal (with margin) plus the fringe cannot reach the
        // brick, and one that contains the centre that deep contains the whole brick.
        const P3 centre = (blo + bhi) * 0.5;
        const double reach = 1.2 * 0.5 * len(bhi - blo);
        bool inside = false;
        cand.clear();
        for (const Prim& p : op.prims) {
          if (p.lo.x - fr > bhi.x || p.hi.x + fr < blo.x || p.lo.y - fr > bhi.y ||
              p.hi.y + fr < blo.y || p.lo.z - fr > bhi.z || p.hi.z + fr < blo.z)
            continue;
          const double dc = sdf(p, centre);
          if (dc - reach >= fr) continue;
          if (dc + reach <= 0) inside = true;
          cand.push_back(&p);
        }
        if (cand.empty()) continue;
        if (op.clipToBone && inside) inside = boneSdf(centre) + reach <= 0;
        for (int k = std::max(kb, k0); k <= std::min(ke, k1 - 1); ++k)
          for (int j = jb; j <= je; ++j)
            for (int i = ib; i <= ie; ++i) {
              const std::size_t v = t.index(i, j, k, g.n);
              if (inside) {
                paint(t, v, -1.0, g.s, op.label, op.hu);
                continue;
              }
              const P3 p{g.pos(i), g.pos(j), g.pos(k)};
              double d = 1e9;
              for (const Prim* c : cand) {
                d = std::min(d, sdf(*c, p));
                if (d <= 0) break;  // inside: the exact depth does not matter
              }
              if (op.clipToBone && d < fr) d = std::max(d, boneSdf(p));
              if (d < fr) paint(t, v, d, g.s, op.label, op.hu);
            }
      }
    }
  }
}

// Scanner noise: triangular, within +-20 HU, from a hash of the voxel's global index so that it is
// the same whatever the slab split.
void noisePass(const Grid& g, int k0, int k1, Target t) {
  for (int k = k0; k < k1; ++k)
    for (int j = 0; j < g.n; ++j)
      for (int i = 0; i < g.n; ++i) {
        const std::size_t v = t.index(i, j, k, g.n);
        uint64_t h = static_cast<uint64_t>(v) + 0x9E3779B97F4A7C15ULL;  // splitmix64 finalizer
        h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ULL;
        h = (h ^ (h >> 27)) * 0x94D049BB133111EBULL;
        h ^= h >> 31;
        const int64_t sum = static_cast<int64_t>((h & 0xFFFF) + ((h >> 16) & 0xFFFF));
        const int noise = static_cast<int>(sum * 41 / 131071) - 20;  // two uniforms: triangular
        t.hu[v] = toHu(static_cast<double>(t.hu[v]) + noise);
      }
}

struct SegmentDef {
  uint8_t label;
  const char* name;
  int r, g, b;  // FIVRS colour table (labels.json) where the name exists there
  double hardness;
};

// Colours from the FIVRS table; the split sinus/dura and the labyrinth parts reuse their parent's
// colour, varied just enough to tell them apart.
const SegmentDef kSegments[] = {
    {kBone, "Bone", 255, 249, 219, 1.0},
    {kSigmoid, "Sigmoid_Sinus", 110, 184, 209, 0.3},
    {kDura, "Dura_Tegmen", 140, 200, 226, 0.3},
    {kEac, "EAC", 255, 225, 214, 0.3},
    {kTmj, "TMJ", 100, 0, 0, 0.4},
    {kIca, "ICA", 216, 100, 79, 0.3},
    {kIac, "IAC", 244, 142, 52, 0.3},
    {kCanals, "Semicircular_Canals", 91, 123, 91, 0.3},
    {kVestibule, "Vestibule", 110, 146, 120, 0.3},
    {kCochlea, "Cochlea", 137, 178, 98, 0.3},
    {kFacial, "Facial_Nerve", 244, 214, 49, 0.3},
    {kChorda, "Chorda_Tympani", 151, 131, 29, 0.3},
    {kMalleus, "Malleus", 233, 0, 255, 0.8},
    {kIncus, "Incus", 0, 255, 149, 0.8},
    {kStapes, "Stapes", 63, 0, 255, 0.8},
};

std::string formatMm(double v) {
  // std::to_chars: shortest round-trip form and, unlike printf, never a locale's decimal comma.
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace

bool isDemoUri(const std::string& path) { return path.rfind("demo:", 0) == 0; }

bool parseDemoUri(const std::string& uri, DemoOptions* out, std::string* error) {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!isDemoUri(uri)) return fail("'" + uri + "' is not a demo: use demo:temporal-bone");
  const std::size_t q = uri.find('?');
  const std::string name = uri.substr(5, q == std::string::npos ? std::string::npos : q - 5);
  if (name != kDemoName) return fail("unknown demo '" + name + "': use demo:temporal-bone");
  DemoOptions options;
  std::size_t pos = q == std::string::npos ? uri.size() : q + 1;
  while (pos < uri.size()) {
    std::size_t end = uri.find('&', pos);
    if (end == std::string::npos) end = uri.size();
    const std::string item = uri.substr(pos, end - pos);
    pos = end + 1;
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const std::string value = eq == std::string::npos ? std::string() : item.substr(eq + 1);
    if (key != "spacing") return fail("unknown demo option '" + key + "': use spacing=MM");
    double v = 0;
    const auto res = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || res.ec != std::errc() || res.ptr != value.data() + value.size() ||
        !std::isfinite(v) || v < kDemoMinSpacingMm || v > kDemoMaxSpacingMm)
      return fail("spacing must be between 0.05 and 1 mm");
    options.spacingMm = v;
  }
  if (out) *out = options;
  return true;
}

std::string demoUri(const DemoOptions& options) {
  const std::string base = std::string("demo:") + kDemoName;
  if (options.spacingMm == DemoOptions{}.spacingMm) return base;
  return base + "?spacing=" + formatMm(options.spacingMm);
}

std::shared_ptr<Dataset> makeDemoTemporalBone(const DemoOptions& options) {
  DemoOptions opt = options;
  if (!std::isfinite(opt.spacingMm)) opt.spacingMm = DemoOptions{}.spacingMm;
  opt.spacingMm = std::clamp(opt.spacingMm, kDemoMinSpacingMm, kDemoMaxSpacingMm);

  Grid grid;
  grid.s = opt.spacingMm;
  grid.n = static_cast<int>(std::lround(kCubeMm / grid.s));
  grid.o = -0.5 * (grid.n - 1) * grid.s;  // centre of the cube on LPS (0, 0, 0)

  ImageGeometry geometry;
  geometry.dims = {grid.n, grid.n, grid.n};
  geometry.spacing = {grid.s, grid.s, grid.s};
  geometry.origin = {grid.o, grid.o, grid.o};

  auto image = std::make_shared<Volume>(geometry, ScalarType::Int16);
  auto segmentation = std::make_shared<Segmentation>(geometry, 1);
  const Target target{image->data<int16_t>(), segmentation->layer(0).data<uint8_t>()};

  const std::vector<Op> anatomy = buildAnatomy();
  const Texture texture(grid);
  auto render = [&](int k0, int k1) {
    basePass(grid, texture, k0, k1, target);
    for (const Op& op : anatomy) applyOp(op, grid, k0, k1, target);
    noisePass(grid, k0, k1, target);
  };
  // Slabs along k, one per core: every voxel's value depends only on the ordered operations, so the
  // output is identical for any number of threads.
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1,
                                 std::max(1, std::min(8, grid.n / 16)));
  std::vector<std::thread> workers;
  for (int w = 1; w < threads; ++w) {
    const int k0 = grid.n * w / threads, k1 = grid.n * (w + 1) / threads;
    try {
      workers.emplace_back(render, k0, k1);
    } catch (const std::system_error&) {
      render(k0, k1);  // no thread to be had: same result, just slower
    }
  }
  render(0, grid.n / threads);
  for (std::thread& w : workers) w.join();

  for (const SegmentDef& d : kSegments) {
    Segment s;
    s.id = "Segment_" + std::to_string(d.label);
    s.name = d.name;
    s.labelValue = d.label;
    s.layer = 0;
    s.color = {d.r / 255.0, d.g / 255.0, d.b / 255.0};
    applyTissueDefaults(s);
    s.hardness = d.hardness;  // the demo's own values, tuned for its synthetic anatomy
    segmentation->segments().push_back(s);
  }

  auto dataset = std::make_shared<Dataset>();
  dataset->id = "demo:temporal-bone";
  dataset->name = "Demo temporal bone";
  dataset->description = "Procedural temporal-bone phantom (" + formatMm(grid.s) + " mm)";
  dataset->modality = "CT";
  dataset->format = "demo";
  dataset->sourcePath = demoUri(opt);
  dataset->image = image;
  dataset->segmentation = segmentation;
  return dataset;
}

}  // namespace fivrs
