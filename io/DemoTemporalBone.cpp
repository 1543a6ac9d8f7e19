#include "DemoTemporalBone.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>
#include <thread>
#include <vector>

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

// Small vector algebra (the core Vec3 is a std::array without operators).
struct P3 {
  double x = 0, y = 0, z = 0;
};
P3 operator+(P3 a, P3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
P3 operator-(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
P3 operator*(P3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double len(P3 a) { return std::sqrt(dot(a, a)); }
P3 unit(P3 a) { return a * (1.0 / len(a)); }
P3 cross(P3 a, P3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
P3 pmin(P3 a, P3 b) { return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)}; }
P3 pmax(P3 a, P3 b) { return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}; }
P3 splat(double v) { return {v, v, v}; }

// Labels (the segment table at the end of the file names them).
enum Label : uint8_t {
  kEmpty = 0, kBone, kSigmoid, kDura, kEac, kTmj, kIca, kIac, kCanals, kVestibule, kCochlea,
  kFacial, kChorda, kMalleus, kIncus, kStapes
};

// CT numbers (HU) of the materials.
constexpr double kAir = -1000, kSoft = 40, kBlood = 50, kDuraHu = 55, kNerve = 30, kFluid = 15,
                 kCanalWall = 1400, kOticCapsule = 2000, kOssicle = 1500, kJoint = 80;

// The bone block: a rounded box with the mastoid tip (an ellipsoid) blended on below,
// posterior-lateral. Both are separable per axis, so the base pass tabulates the axis terms.
constexpr double kBoxC[3] = {2.0, 0.0, -2.25}, kBoxHalf[3] = {16.0, 16.0, 12.75}, kBoxR = 4.0;
constexpr double kTipC[3] = {-7.5, 8.5, -14.5}, kTipR[3] = {5.0, 5.5, 5.0}, kTipMin = 5.0;
double boxTerm(int axis, double x) {
  return std::abs(x - kBoxC[axis]) - (kBoxHalf[axis] - kBoxR);
}
double tipTerm(int axis, double x) { return (x - kTipC[axis]) / kTipR[axis]; }
double boneSdfFromTerms(double bx, double by, double bz, double tx, double ty, double tz) {
  const double ox = std::max(bx, 0.0), oy = std::max(by, 0.0), oz = std::max(bz, 0.0);
  const double o2 = ox * ox + oy * oy + oz * oz;
  const double block =
      (o2 > 0 ? std::sqrt(o2) : 0.0) + std::min(std::max(bx, std::max(by, bz)), 0.0) - kBoxR;
  // Polynomial smooth minimum with the tip (no crease where it meets the block). Most voxels are
  // far enough from the tip that the minimum is the block itself: test that on the squared
  // ellipsoid radius, which saves the square root (this runs for every voxel).
  constexpr double kSmooth = 2.5;
  const double q2 = tx * tx + ty * ty + tz * tz, lim = (block + kSmooth) / kTipMin + 1.0;
  if (lim <= 0 || q2 >= lim * lim) return block;
  const double tip = (std::sqrt(q2) - 1.0) * kTipMin;
  const double h = std::clamp(0.5 + 0.5 * (tip - block) / kSmooth, 0.0, 1.0);
  return tip + (block - tip) * h - kSmooth * h * (1.0 - h);
}
double boneSdf(P3 p) {
  return boneSdfFromTerms(boxTerm(0, p.x), boxTerm(1, p.y), boxTerm(2, p.z), tipTerm(0, p.x),
                          tipTerm(1, p.y), tipTerm(2, p.z));
}
double ellipsoidSdf(P3 p, P3 c, P3 r) {
  // Not an exact distance: (|q/r| - 1) * min(r) has the right sign and is exact on the axes of the
  // smallest radius, which is all partial volume and culling need.
  const P3 q{(p.x - c.x) / r.x, (p.y - c.y) / r.y, (p.z - c.z) / r.z};
  return (len(q) - 1.0) * std::min(r.x, std::min(r.y, r.z));
}
constexpr double kSkinX = -17.5;  // lateral skin surface; air beyond (the EAC opens there)

// Primitives and paint operations.
enum class Kind { Sphere, Ellipsoid, Capsule, Torus, DuraShell };

struct Prim {
  Kind kind = Kind::Sphere;
  P3 a, b;               // centre / capsule start, capsule end
  P3 v;                  // ellipsoid radii, torus unit normal
  double r0 = 0, r1 = 0;  // radius (capsule: at a and b; torus: minor radius r0, major r1)
  // Capsule clipped by the planes through a and b (outward normals na, nb) when set: flat tube
  // ends. Every capsule of a tube carries the tube's end planes, so no rounded joint pokes out.
  bool clipA = false, clipB = false;
  P3 pa, na, pb, nb;
  P3 lo, hi;             // bounding box in mm
};

double sdf(const Prim& p, P3 q) {
  switch (p.kind) {
    case Kind::Sphere: return len(q - p.a) - p.r0;
    case Kind::Ellipsoid: return ellipsoidSdf(q, p.a, p.v);
    case Kind::Capsule: {
      const P3 ab = p.b - p.a;
      const double l2 = dot(ab, ab);
      const double t = std::clamp(l2 > 0 ? dot(q - p.a, ab) / l2 : 0.0, 0.0, 1.0);
      double d = len(q - (p.a + ab * t)) - (p.r0 + t * (p.r1 - p.r0));
      if (p.clipA) d = std::max(d, dot(q - p.pa, p.na));
      if (p.clipB) d = std::max(d, dot(q - p.pb, p.nb));
      return d;
    }
    case Kind::Torus: {
      const P3 d = q - p.a;
      const double h = dot(d, p.v);
      const double rho = len(d - p.v * h);
      return std::sqrt((rho - p.r1) * (rho - p.r1) + h * h) - p.r0;
    }
    case Kind::DuraShell: {
      // Middle-fossa dura: a 1.2 mm layer on the superior (tegmen) surface of the bone, medial to
      // the squama (x > -9); lateral of that lies temporalis muscle, not dura.
      const double b = boneSdf(q);
      return std::max(std::max(b - 1.2, -b), std::max(6.0 - q.z, -9.0 - q.x));
    }
  }
  return 1e9;
}

struct Op {
  uint8_t label = kEmpty;
  double hu = kAir;
  bool clipToBone = false;  // bony walls of canals end where the bone block ends
  std::vector<Prim> prims;
  P3 lo = splat(1e9), hi = splat(-1e9);

  Op(uint8_t l, double h) : label(l), hu(h) {}
  void add(Prim p) {
    lo = pmin(lo, p.lo);
    hi = pmax(hi, p.hi);
    prims.push_back(p);
  }
  void prim(Kind kind, P3 a, P3 b, P3 v, double r0, double r1, P3 lo, P3 hi) {
    Prim p;
    p.kind = kind, p.a = a, p.b = b, p.v = v, p.r0 = r0, p.r1 = r1, p.lo = lo, p.hi = hi;
    add(p);
  }
  void sphere(P3 c, double r) { prim(Kind::Sphere, c, c, {}, r, r, c - splat(r), c + splat(r)); }
  void ellipsoid(P3 c, P3 r) { prim(Kind::Ellipsoid, c, c, r, 0, 0, c - r, c + r); }
  void capsule(P3 a, P3 b, double ra, double rb) {
    const P3 r = splat(std::max(ra, rb));
    prim(Kind::Capsule, a, b, {}, ra, rb, pmin(a, b) - r, pmax(a, b) + r);
  }
  void torus(P3 c, P3 normal, double major, double minor) {
    const P3 r = splat(major + minor);
    prim(Kind::Torus, c, c, unit(normal), minor, major, c - r, c + r);
  }
  // A tube along a polyline whose radius goes linearly (by arc length) from r0 to r1. Consecutive
  // capsules share rounded joints, so the union has no gaps at bends.
  void tube(const std::vector<P3>& pts, double r0, double r1, bool flatStart = false,
            bool flatEnd = false) {
    double total = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) total += len(pts[i] - pts[i - 1]);
    if (total <= 0) return;
    const std::size_t first = prims.size();
    double s = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const double l = len(pts[i] - pts[i - 1]);
      capsule(pts[i - 1], pts[i], r0 + (r1 - r0) * s / total, r0 + (r1 - r0) * (s + l) / total);
      s += l;
    }
    for (std::size_t i = first; i < prims.size(); ++i) {
      Prim& p = prims[i];
      p.clipA = flatStart, p.pa = pts.front(), p.na = unit(pts[0] - pts[1]);
      p.clipB = flatEnd, p.pb = pts.back(), p.nb = unit(pts.back() - pts[pts.size() - 2]);
    }
  }
};

// Uniform Catmull-Rom through the control points, sampled about every stepMm: smooth anatomical
// curves from a handful of landmarks, independent of the voxel size.
std::vector<P3> smoothCurve(const std::vector<P3>& c, double stepMm = 0.5) {
  std::vector<P3> out{c.front()};
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const P3 p0 = c[i == 0 ? 0 : i - 1], p1 = c[i], p2 = c[i + 1];
    const P3 p3 = c[std::min(i + 2, c.size() - 1)];
    const int n = std::max(1, static_cast<int>(std::ceil(len(p2 - p1) / stepMm)));
    for (int s = 1; s <= n; ++s) {
      const double t = static_cast<double>(s) / n, t2 = t * t, t3 = t2 * t;
      out.push_back((p1 * 2.0 + (p2 - p0) * t + (p0 * 2.0 - p1 * 5.0 + p2 * 4.0 - p3) * t2 +
                     (p1 * 3.0 - p0 - p2 * 3.0 + p3) * t3) * 0.5);
    }
  }
  return out;
}

// A 64-bit LCG (Knuth's MMIX constants): the standard distributions are implementation-defined,
// and the phantom must be the same on every platform.
struct Lcg {
  uint64_t state;
  double next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
  }
};

// The anatomy, in paint order.
std::vector<Op> buildAnatomy() {
  std::vector<Op> ops;
  ops.reserve(64);  // references returned by op() stay valid
  auto op = [&ops](uint8_t label, double hu) -> Op& { return ops.emplace_back(label, hu); };
  // Cortical wall of a canal, kept inside the bone (no bony pipes in the soft tissue).
  auto wall = [&op](const std::vector<P3>& pts, double radius) {
    Op& w = op(kBone, kCanalWall);
    w.clipToBone = true;
    w.tube(pts, radius, radius);
  };

  // Landmarks shared by several structures.
  const P3 antrum{-7.0, 5.5, 4.0};
  const P3 vestibule{3.0, 1.0, 0.3}, vestibuleR{1.7, 2.3, 1.7};
  const P3 lscC{0.9, 4.4, 3.0}, lscN{0.0, 0.25, 1.0};   // lateral canal, tilted up in front
  const P3 sscC{4.4, 1.3, 3.7}, sscN{1.0, -1.0, 0.0};   // superior: plane runs anterolateral
  const P3 pscC{2.3, 3.6, -0.7}, pscN{1.0, 1.0, 0.0};   // posterior: parallel to petrous face
  const double canalR = 2.8, canalTube = 0.42, sscR = 3.0;
  // Cochlea: anteromedial to the vestibule, base facing the IAC, apex pointing anterolateral-down.
  const P3 cochleaBase{5.8, -4.8, -1.2};
  const P3 axis = unit({-0.55, -0.65, -0.35});
  const P3 toVest = vestibule - cochleaBase;
  const P3 e1 = unit(toVest - axis * dot(toVest, axis)), e2 = cross(axis, e1);
  std::vector<P3> spiral;
  const double turns = 2.5, kTwoPi = 6.283185307179586;
  const int nSpiral = 150;
  for (int s = 0; s <= nSpiral; ++s) {
    const double u = static_cast<double>(s) / nSpiral, th = u * turns * kTwoPi;
    const double rad = 3.4 - 2.4 * u;
    spiral.push_back(cochleaBase + e1 * (rad * std::cos(th)) + e2 * (rad * std::sin(th)) +
                     axis * (3.8 * u));
  }
  // EAC axis from the concha (lateral skin) to the tympanic membrane; the lumen stops 0.3 mm short
  // of the lining so that the drum is a soft-tissue disc.
  const auto eacAxis = [](double medialX) {
    return smoothCurve({{-21.0, -3.6, -0.8}, {-13.0, -4.0, -0.2}, {medialX, -4.4, -0.6}});
  };
  const std::vector<P3> facial = smoothCurve({
      {12.0, 0.2, 1.9},    // meatal segment, anterosuperior in the IAC
      {7.6, -0.3, 2.1},    // fundus
      {5.6, -2.0, 2.8},    // labyrinthine segment, between cochlea and superior canal
      {3.8, -3.6, 3.4},    // geniculate ganglion
      {1.8, -2.6, 2.6},    // first genu, turning posterior
      {0.6, -0.4, 2.0},    // tympanic segment on the medial wall of the middle ear
      {-0.2, 2.2, 1.4},    // above the oval window, below the lateral canal
      {-1.3, 4.6, 0.2},    // second genu, behind the EAC
      {-1.9, 5.6, -3.0},   // mastoid segment descending
      {-2.4, 6.0, -8.0},   // (chorda tympani leaves here)
      {-2.8, 6.2, -13.0},
      {-3.0, 6.3, -17.5},  // stylomastoid foramen, medial to the mastoid tip
  });

  // Mastoid air cells, clustered around the antrum in the posterior-lateral mastoid. A fixed seed
  // and a fixed candidate count make the cells identical on every run and at every voxel size.
  {
    Op& cells = op(kEmpty, kAir);
    Lcg rng{0x5EEDF1B5ULL};
    for (int n = 0; n < 4000 && cells.prims.size() < 340; ++n) {
      const P3 p{-13.5 + 11.5 * rng.next(), -1.0 + 17.5 * rng.next(), -19.0 + 28.0 * rng.next()};
      const double u = rng.next(), pick = rng.next();
      const double d = len(p - antrum), w = 1.0 / (1.0 + (d / 7.5) * (d / 7.5));
      const double r = 0.5 + 1.4 * u * (0.4 + 0.6 * w);  // largest cells near the antrum
      if (-boneSdf(p) < r + 1.2 || pick > 1.5 * w) continue;  // keep a 1.2 mm outer cortex
      cells.sphere(p, r);
    }
  }
  {  // Middle ear cleft: tympanic cavity, aditus, antrum, Eustachian tube.
    Op& cleft = op(kEmpty, kAir);
    cleft.ellipsoid({-2.4, -3.0, 0.5}, {3.1, 4.5, 5.5});
    cleft.capsule({-3.2, 0.0, 4.2}, {-5.5, 3.8, 4.2}, 1.4, 1.4);
    cleft.sphere(antrum, 2.8);
    cleft.capsule({-1.5, -7.0, -0.5}, {2.5, -15.5, -3.0}, 1.0, 0.7);
  }
  {  // Otic capsule: the densest bone of the body, around the whole labyrinth.
    Op& capsule = op(kBone, kOticCapsule);
    capsule.ellipsoid(vestibule, vestibuleR + splat(1.2));
    capsule.torus(lscC, lscN, canalR, canalTube + 1.0);
    capsule.torus(sscC, sscN, sscR, canalTube + 1.0);
    capsule.torus(pscC, pscN, canalR, canalTube + 1.0);
    capsule.tube(spiral, 1.75, 1.4);
    capsule.capsule(spiral.front(), vestibule, 1.7, 1.7);
  }
  op(kEmpty, kAir).capsule({-1.6, -0.5, 0.3}, {1.0, 0.6, 0.3}, 1.1, 1.1);  // oval window niche
  op(kDura, kDuraHu).prim(Kind::DuraShell, {}, {}, {}, 0, 0, {-9, -17.5, 6}, {19.5, 17.5, 12});
  // Sigmoid sinus: from the transverse sinus (posterior-superior) down through the posterior
  // mastoid to the jugular bulb below the labyrinth, in a groove of cortical bone (sinus plate).
  const std::vector<P3> sinus = smoothCurve({{-3.0, 17.5, 10.8}, {-5.0, 14.5, 6.0},
                                             {-5.5, 13.2, 0.0}, {-4.5, 13.0, -5.0},
                                             {-1.5, 12.5, -9.5}, {3.0, 9.5, -12.5},
                                             {7.5, 6.0, -13.5}, {8.5, 5.0, -21.0}},
                                            1.0);
  wall(sinus, 3.8);
  op(kSigmoid, kBlood).tube(sinus, 3.0, 3.0);
  // Petrous ICA: vertical segment up from the skull base, genu, horizontal segment anteromedially.
  const std::vector<P3> ica = smoothCurve({{6.5, -11.0, -21.0}, {7.0, -11.5, -10.5},
                                           {9.5, -13.0, -8.8}, {13.0, -15.0, -8.0},
                                           {21.0, -18.5, -7.0}},
                                           1.0);
  wall(ica, 3.3);
  op(kIca, kBlood).tube(ica, 2.5, 2.5);
  op(kIac, kFluid).tube({{21.0, 1.5, 0.6}, {7.2, 0.5, 0.8}}, 2.0, 2.0, true, false);
  // Fallopian canal from the fundus to the foramen (not inside the IAC, which holds CSF), then the
  // chorda (so the nerve overwrites its root, keeping both connected), then the nerve itself.
  {
    std::vector<P3> canal;
    for (const P3& p : facial)
      if (p.x < 7.6) canal.push_back(p);
    wall(canal, 1.05);
  }
  op(kChorda, kNerve).tube(smoothCurve({{-2.4, 6.0, -8.0}, {-3.0, 5.0, -5.8}, {-3.7, 3.0, -2.6},
                                        {-4.1, 0.6, 0.6}, {-3.8, -2.3, 2.2}, {-3.7, -5.2, 3.0},
                                        {-4.2, -8.3, 3.6}, {-4.6, -11.0, 3.8}}),
                           0.28, 0.25);
  op(kFacial, kNerve).tube(facial, 0.6, 0.6);
  // Membranous labyrinth spaces (perilymph/endolymph).
  op(kVestibule, kFluid).ellipsoid(vestibule, vestibuleR);
  {
    Op& canals = op(kCanals, kFluid);
    canals.torus(lscC, lscN, canalR, canalTube);
    canals.torus(sscC, sscN, sscR, canalTube);
    canals.torus(pscC, pscN, canalR, canalTube);
  }
  {
    Op& cochlea = op(kCochlea, kFluid);
    cochlea.tube(spiral, 0.75, 0.4);
    cochlea.capsule(spiral.front(), vestibule, 0.7, 0.7);  // basal hook into the vestibule
  }
  // EAC: skin-lined air canal from the concha to the tympanic membrane (the last 0.3 mm of lining).
  op(kEac, kSoft).tube(eacAxis(-5.4), 3.5, 3.5, true, true);
  op(kEac, kAir).tube(eacAxis(-5.7), 3.0, 3.0, true, true);
  {  // Ossicular chain: malleus handle on the drum, incus body beside the malleus head in the
     // attic, stapes footplate in the oval window.
    Op& malleus = op(kMalleus, kOssicle);
    malleus.sphere({-3.3, -3.6, 3.9}, 1.05);
    malleus.capsule({-3.3, -3.6, 3.9}, {-4.0, -3.75, 2.3}, 0.5, 0.45);
    malleus.capsule({-4.0, -3.75, 2.3}, {-5.0, -3.95, -0.9}, 0.38, 0.3);
    malleus.capsule({-4.0, -3.75, 2.4}, {-4.7, -3.8, 2.6}, 0.3, 0.3);
    Op& incus = op(kIncus, kOssicle);
    incus.sphere({-3.1, -1.5, 3.7}, 1.0);
    incus.capsule({-3.1, -1.5, 3.7}, {-3.2, 0.7, 4.1}, 0.5, 0.3);
    incus.capsule({-3.1, -1.5, 3.7}, {-2.4, -0.9, 0.7}, 0.4, 0.3);
    incus.capsule({-2.4, -0.9, 0.7}, {-1.75, -0.55, 0.35}, 0.3, 0.3);
    Op& stapes = op(kStapes, kOssicle);
    const P3 head{-1.5, -0.4, 0.3}, foot{1.1, 0.6, 0.3};
    stapes.sphere(head, 0.35);
    stapes.capsule(head, foot + P3{0, -0.7, 0}, 0.22, 0.22);
    stapes.capsule(head, foot + P3{0, 0.7, 0}, 0.22, 0.22);
    stapes.capsule(foot + P3{0, -0.8, 0}, foot + P3{0, 0.8, 0}, 0.35, 0.35);
  }
  op(kTmj, kJoint).ellipsoid({-10.5, -13.0, -1.0}, {4.0, 2.8, 3.0});
  return ops;
}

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
    s.critical = isCriticalByDefault(s.name);
    s.hardness = d.hardness;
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
