#include "NrrdLayout.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>

namespace fivrs {

namespace {

// Kinds that mean "a sample position in space" (teem's domain kinds, plus unknown ones).
bool isSpatialKind(const std::string& kind) {
  return kind.empty() || kind == "domain" || kind == "space" || kind == "???" || kind == "none";
}

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Completes the columns given so far to a right-handed orthonormal frame, so a 1-D or 2-D file
// still gets a valid 3-D direction matrix.
void completeFrame(std::array<Vec3, 3>& cols, int given) {
  if (given <= 0) cols[0] = {1, 0, 0};
  if (given <= 1) {
    // The basis vector least aligned with column 0, made orthogonal to it.
    Vec3 e{0, 0, 0};
    int best = 0;
    for (int a = 1; a < 3; ++a)
      if (std::fabs(cols[0][a]) < std::fabs(cols[0][best])) best = a;
    e[best] = 1;
    const double p = dot(e, cols[0]);
    Vec3 v{e[0] - p * cols[0][0], e[1] - p * cols[0][1], e[2] - p * cols[0][2]};
    const double n = norm(v);
    cols[1] = {v[0] / n, v[1] / n, v[2] / n};
  }
  if (given <= 2) cols[2] = cross(cols[0], cols[1]);
}

}  // namespace

bool computeNrrdLayout(const NrrdInfo& info, NrrdLayout* layout, std::string* why) {
  *layout = NrrdLayout();
  const int dim = info.dimension;
  const bool hasDirections = !info.spaceDirections.empty();
  std::vector<bool> spatial(static_cast<std::size_t>(dim), false);
  for (int a = 0; a < dim; ++a)
    spatial[a] = hasDirections ? info.spaceDirections[a].has_value()
                               : isSpatialKind(info.kinds.empty() ? std::string() : info.kinds[a]);
  // Without space directions a 4-D file of "domain" axes may still be a 3-D volume with a
  // trailing size-1 axis: drop such axes from the end until three remain.
  int spatialCount = static_cast<int>(std::count(spatial.begin(), spatial.end(), true));
  for (int a = dim - 1; a >= 0 && spatialCount > 3 && !hasDirections; --a)
    if (spatial[a] && info.sizes[a] == 1) {
      spatial[a] = false;
      --spatialCount;
    }
  if (spatialCount > 3) {
    *why = "it has " + std::to_string(spatialCount) +
           " spatial axes; only volumes of up to three spatial axes can be loaded";
    return false;
  }
  layout->elementCount = 1;
  for (int a = 0; a < dim; ++a) {
    // Overflow is ruled out by the caller (checked product of sizes), but be safe here too.
    if (info.sizes[a] != 0 && layout->elementCount > UINT64_MAX / info.sizes[a]) {
      *why = "the product of its sizes overflows 64 bits; the header is wrong";
      return false;
    }
    layout->elementCount *= info.sizes[a];
    if (spatial[a]) {
      layout->spatialAxes.push_back(a);
      if (info.sizes[a] > static_cast<std::uint64_t>(INT_MAX)) {
        *why = "axis " + std::to_string(a) + " has " + std::to_string(info.sizes[a]) +
               " samples, more than a volume axis can index";
        return false;
      }
    } else if (info.sizes[a] > 1) {
      if (layout->listAxis >= 0) {
        *why = "axes " + std::to_string(layout->listAxis) + " and " + std::to_string(a) +
               " are both non-spatial with several samples; only one component axis is supported";
        return false;
      }
      layout->listAxis = a;
      layout->listSize = info.sizes[a];
    }
  }
  if (layout->listAxis >= 0) {
    for (int a = 0; a < layout->listAxis; ++a) layout->innerCount *= info.sizes[a];
    for (int a = layout->listAxis + 1; a < dim; ++a) layout->outerCount *= info.sizes[a];
  }

  ImageGeometry& g = layout->geometry;
  const int n = static_cast<int>(layout->spatialAxes.size());
  for (int c = 0; c < 3; ++c) g.dims[c] = c < n ? static_cast<int>(info.sizes[layout->spatialAxes[c]]) : 1;

  std::array<Vec3, 3> cols{};
  Vec3 origin{0, 0, 0};
  bool degenerate = false;
  if (hasDirections) {
    for (int c = 0; c < n; ++c) {
      const std::vector<double>& d = *info.spaceDirections[layout->spatialAxes[c]];
      // A "-time" space has a 4th (time) component; a 2-D space lacks z.
      Vec3 v{d.size() > 0 ? d[0] : 0.0, d.size() > 1 ? d[1] : 0.0, d.size() > 2 ? d[2] : 0.0};
      const double len = norm(v);
      if (!(len > 0) || !std::isfinite(len)) {
        degenerate = true;
        v = {0, 0, 0};
        v[c] = 1;
        g.spacing[c] = 1;
      } else {
        g.spacing[c] = len;
        v = {v[0] / len, v[1] / len, v[2] / len};
      }
      cols[c] = v;
    }
    completeFrame(cols, n);
    if (info.spaceOrigin)
      for (int r = 0; r < 3 && r < static_cast<int>(info.spaceOrigin->size()); ++r) origin[r] = (*info.spaceOrigin)[r];
    if (!std::isfinite(origin[0]) || !std::isfinite(origin[1]) || !std::isfinite(origin[2])) {
      degenerate = true;
      origin = {0, 0, 0};
    }
    // To LPS: RAS flips x and y, LAS flips y. scanner-xyz is DICOM's scanner frame, which is LPS
    // (3D Slicer and ITK read it so).
    const std::string& s = info.space;
    const bool flipX = s.rfind("right-anterior-superior", 0) == 0;
    const bool flipY = flipX || s.rfind("left-anterior-superior", 0) == 0;
    for (int c = 0; c < 3; ++c) {
      if (flipX) cols[c][0] = -cols[c][0];
      if (flipY) cols[c][1] = -cols[c][1];
    }
    if (flipX) origin[0] = -origin[0];
    if (flipY) origin[1] = -origin[1];
    if (s.empty() || s.rfind("3d-", 0) == 0)
      layout->warnings.push_back(
          {"no-geometry", "space '" + (s.empty() ? std::string("(only a space dimension)") : s) +
                              "' does not say how the axes lie in the patient; read as LPS"});
    if (degenerate)
      layout->warnings.push_back({"no-geometry", "a space direction or the origin is zero or not finite; "
                                                 "that axis uses 1 mm along its index direction"});
  } else {
    for (int c = 0; c < 3; ++c) {
      cols[c] = {0, 0, 0};
      cols[c][c] = 1;
    }
    for (int c = 0; c < n; ++c) {
      const double s = info.spacings.empty() ? NAN : info.spacings[layout->spatialAxes[c]];
      if (std::isfinite(s) && s != 0) {
        g.spacing[c] = std::fabs(s);
        if (s < 0) cols[c][c] = -1;  // teem: a negative spacing runs the axis backwards
      }
    }
    if (info.spacings.empty())
      layout->warnings.push_back({"no-geometry", "the header has neither 'space directions' nor 'spacings': "
                                                 "1 mm voxels, identity orientation, origin 0"});
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g.direction[r * 3 + c] = cols[c][r] == 0 ? 0.0 : cols[c][r];  // no -0
  for (int r = 0; r < 3; ++r) g.origin[r] = origin[r] == 0 ? 0.0 : origin[r];

  // Tell the user when the grid is not aligned with the patient axes, as the DICOM reader does.
  bool aligned = true;
  for (double x : g.direction)
    if (std::fabs(x) > 1e-4 && std::fabs(std::fabs(x) - 1) > 1e-4) aligned = false;
  const double shear = std::max({std::fabs(dot(cols[0], cols[1])), std::fabs(dot(cols[0], cols[2])),
                                 std::fabs(dot(cols[1], cols[2]))});
  if (shear > 1e-4)
    layout->warnings.push_back({"oblique", "the axes are not perpendicular (sheared grid); views assume "
                                           "perpendicular axes"});
  else if (!aligned)
    layout->warnings.push_back({"oblique", "the grid is rotated against the patient axes"});
  return true;
}

std::vector<std::array<double, 3>> spaceDirectionsOf(const ImageGeometry& g) {
  std::vector<std::array<double, 3>> out(3);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c][r] = g.direction[r * 3 + c] * g.spacing[c];
  return out;
}

}  // namespace fivrs
