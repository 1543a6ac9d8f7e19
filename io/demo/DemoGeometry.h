#pragma once
// The building blocks of the procedural phantoms (internal to io/): small vector algebra in
// millimetres, primitives with signed distance functions, paint operations that union primitives,
// smooth curves through landmarks and a portable random generator. Everything is inline: the
// rasterizer evaluates these per voxel.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace fivrs::demo {

// Small vector algebra (the core Vec3 is a std::array without operators).
struct P3 {
  double x = 0, y = 0, z = 0;
};
inline P3 operator+(P3 a, P3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline P3 operator-(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline P3 operator*(P3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double len(P3 a) { return std::sqrt(dot(a, a)); }
inline P3 unit(P3 a) { return a * (1.0 / len(a)); }
inline P3 cross(P3 a, P3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline P3 pmin(P3 a, P3 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
inline P3 pmax(P3 a, P3 b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
inline P3 splat(double v) { return {v, v, v}; }

// The bone block of the temporal-bone phantom: a rounded box with the mastoid tip (an ellipsoid)
// blended on below, posterior-lateral. Both are separable per axis, so the base pass tabulates the
// axis terms. It lives with the primitives because the dura shell primitive follows its surface.
inline constexpr double kBoxC[3] = {2.0, 0.0, -2.25}, kBoxHalf[3] = {16.0, 16.0, 12.75},
                        kBoxR = 4.0;
inline constexpr double kTipC[3] = {-7.5, 8.5, -14.5}, kTipR[3] = {5.0, 5.5, 5.0},
                        kTipMin = 5.0;
inline double boxTerm(int axis, double x) {
  return std::abs(x - kBoxC[axis]) - (kBoxHalf[axis] - kBoxR);
}
inline double tipTerm(int axis, double x) { return (x - kTipC[axis]) / kTipR[axis]; }
inline double boneSdfFromTerms(double bx, double by, double bz, double tx, double ty, double tz) {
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
inline double boneSdf(P3 p) {
  return boneSdfFromTerms(boxTerm(0, p.x), boxTerm(1, p.y), boxTerm(2, p.z), tipTerm(0, p.x),
                          tipTerm(1, p.y), tipTerm(2, p.z));
}
inline double ellipsoidSdf(P3 p, P3 c, P3 r) {
  // Not an exact distance: (|q/r| - 1) * min(r) has the right sign and is exact on the axes of the
  // smallest radius, which is all partial volume and culling need.
  const P3 q{(p.x - c.x) / r.x, (p.y - c.y) / r.y, (p.z - c.z) / r.z};
  return (len(q) - 1.0) * std::min(r.x, std::min(r.y, r.z));
}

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

inline double sdf(const Prim& p, P3 q) {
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
  uint8_t label = 0;        // label value painted inside (the constructor sets both)
  double hu = 0;            // CT value (HU) inside, blended over the one-voxel fringe
  bool clipToBone = false;  // bony walls of canals end where the bone block ends
  std::vector<Prim> prims;
  P3 lo = splat(1e9), hi = splat(-1e9);

  Op(uint8_t l, double h) : label(l), hu(h) {}
  void add(Prim p) {
    lo = pmin(lo, p.lo);
    hi = pmax(hi, p.hi);
    prims.push_back(p);
  }
  void prim(Kind kind, P3 a, P3 b, P3 v, double r0, double r1, P3 boxLo, P3 boxHi) {
    Prim p;
    p.kind = kind, p.a = a, p.b = b, p.v = v, p.r0 = r0, p.r1 = r1, p.lo = boxLo, p.hi = boxHi;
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
inline std::vector<P3> smoothCurve(const std::vector<P3>& c, double stepMm = 0.5) {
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

}  // namespace fivrs::demo
