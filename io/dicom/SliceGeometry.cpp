#include "SliceGeometry.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "SeriesGrouper.h"

namespace fivrs::dicom {

namespace {

constexpr double kPi = 3.14159265358979323846;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scaled(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Vec3 normalized(const Vec3& a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? scaled(a, 1.0 / l) : Vec3{0, 0, 0};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::string mm(double v, int digits = 4) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

std::string fileName(const DicomFile* f) { return std::filesystem::path(f->path).filename().string(); }

// Row, column and normal of an orientation, made exactly orthonormal (IOP is written with 6
// digits, so its two vectors are orthogonal only to about 1e-6).
void axesOf(const std::array<double, 6>& o, Vec3* r, Vec3* c, Vec3* n) {
  *r = normalized({o[0], o[1], o[2]});
  Vec3 col{o[3], o[4], o[5]};
  *c = normalized(sub(col, scaled(*r, dot(col, *r))));
  *n = cross(*r, *c);
}

void setDirection(ImageGeometry* g, const Vec3& r, const Vec3& c, const Vec3& n) {
  for (int row = 0; row < 3; ++row) {
    g->direction[static_cast<std::size_t>(row * 3 + 0)] = r[static_cast<std::size_t>(row)];
    g->direction[static_cast<std::size_t>(row * 3 + 1)] = c[static_cast<std::size_t>(row)];
    g->direction[static_cast<std::size_t>(row * 3 + 2)] = n[static_cast<std::size_t>(row)];
  }
}

void checkOblique(const Vec3& r, const Vec3& c, std::vector<Warning>* w) {
  auto offAxisDeg = [](const Vec3& v) {
    const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
    return std::acos(std::min(1.0, m)) * 180.0 / kPi;
  };
  const double limitDeg = std::acos(1.0 - SliceGeometry::kObliqueTolerance) * 180.0 / kPi;
  const double ar = offAxisDeg(r), ac = offAxisDeg(c);
  if (ar > limitDeg || ac > limitDeg)
    w->push_back({"oblique", "the image planes are oblique: rows " + mm(ar, 3) + " deg and columns " +
                                 mm(ac, 3) + " deg off the nearest patient (LPS) axis; the "
                                 "direction matrix keeps the true orientation"});
}

// The median of the next few steps: robust against one gap or one odd step at a run's start.
double localStep(const std::vector<double>& steps, std::size_t from) {
  std::vector<double> w(steps.begin() + static_cast<std::ptrdiff_t>(from),
                        steps.begin() + static_cast<std::ptrdiff_t>(std::min(steps.size(), from + 5)));
  std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(w.size() / 2), w.end());
  return w[w.size() / 2];
}

// Whether `step` fits a run of step `ref`: about equal, or a whole multiple (missing slices).
bool fitsRun(double step, double ref) {
  const double tol = SliceGeometry::kRegularTolerance * ref;
  const double n = std::round(step / ref);
  return n >= 1 && n <= 64 && std::abs(step - n * ref) <= tol * std::max(1.0, n / 2);
}

SlicePlan planRun(const std::vector<const DicomFrame*>& frames,
                  const std::vector<const DicomFile*>& files, const std::vector<int>& run,
                  const std::vector<double>& proj, const Vec3& r, const Vec3& c, const Vec3& n) {
  SlicePlan p;
  const DicomFrame& f0 = *frames[static_cast<std::size_t>(run.front())];
  const DicomFile& file0 = *files[static_cast<std::size_t>(run.front())];
  ImageGeometry& g = p.geometry;
  g.origin = f0.position;
  g.spacing = {f0.pixelSpacing[1], f0.pixelSpacing[0], 1.0};
  setDirection(&g, r, c, n);
  checkOblique(r, c, &p.warnings);
  if (run.size() == 1) {
    // One slice: no positions to measure a step; its thickness is its natural extent.
    g.spacing[2] = f0.sliceThickness > 0 ? f0.sliceThickness
                   : file0.spacingBetweenSlices > 0 ? file0.spacingBetweenSlices : 1.0;
    g.dims = {file0.columns, file0.rows, 1};
    p.slots = {run.front()};
    return p;
  }
  const double first = proj[static_cast<std::size_t>(run.front())];
  const double last = proj[static_cast<std::size_t>(run.back())];
  std::vector<double> steps;
  for (std::size_t i = 1; i < run.size(); ++i)
    steps.push_back(proj[static_cast<std::size_t>(run[i])] - proj[static_cast<std::size_t>(run[i - 1])]);
  const double ref = localStep(steps, 0);
  const int slotsTotal = static_cast<int>(std::lround((last - first) / ref)) + 1;
  const double step = (last - first) / (slotsTotal - 1);
  g.spacing[2] = step;
  g.dims = {file0.columns, file0.rows, slotsTotal};
  p.slots.assign(static_cast<std::size_t>(slotsTotal), -1);
  double maxError = 0, minStep = 1e300, maxStep = 0;
  for (std::size_t i = 0; i < run.size(); ++i) {
    const double d = proj[static_cast<std::size_t>(run[i])] - first;
    const int k = std::clamp(static_cast<int>(std::lround(d / step)), 0, slotsTotal - 1);
    p.slots[static_cast<std::size_t>(k)] = run[i];
    maxError = std::max(maxError, std::abs(d - k * step));
    if (i > 0) {
      const double gap = steps[i - 1] / std::max(1.0, std::round(steps[i - 1] / step));
      minStep = std::min(minStep, gap);
      maxStep = std::max(maxStep, gap);
    }
  }
  const int missing = static_cast<int>(std::count(p.slots.begin(), p.slots.end(), -1));
  if (missing > 0)
    p.warnings.push_back({"missing-slices",
                          std::to_string(missing) + " slice position(s) of the " + mm(step) +
                              " mm grid have no image (gaps in the series); they are filled "
                              "with the volume's minimum value"});
  if (maxError > SliceGeometry::kPositionToleranceMm)
    p.warnings.push_back({"irregular-spacing",
                          "slice steps vary from " + mm(minStep) + " to " + mm(maxStep) +
                              " mm; slices are placed at their mean step " + mm(step, 6) +
                              " mm, at most " + mm(maxError, 3) + " mm from their recorded "
                              "positions"});

  // Gantry tilt: the stack advances off the normal, so each slice's pixels drift in-plane.
  const Vec3 total = sub(frames[static_cast<std::size_t>(run.back())]->position, f0.position);
  const Vec3 drift = sub(total, scaled(n, dot(total, n)));
  const double driftMm = std::sqrt(dot(drift, drift));
  const double pixel = std::min(g.spacing[0], g.spacing[1]);
  if (driftMm > 0.5 * pixel) {
    p.shifts.assign(static_cast<std::size_t>(slotsTotal), {0.0, 0.0});
    for (int k = 0; k < slotsTotal; ++k) {
      const int idx = p.slots[static_cast<std::size_t>(k)];
      if (idx < 0) continue;
      const Vec3 d = sub(frames[static_cast<std::size_t>(idx)]->position, f0.position);
      const Vec3 o = sub(d, scaled(n, dot(d, n)));
      p.shifts[static_cast<std::size_t>(k)] = {-dot(o, r) / g.spacing[0], -dot(o, c) / g.spacing[1]};
    }
    const double angle = std::atan2(driftMm, last - first) * 180.0 / kPi;
    p.warnings.push_back({"gantry-tilt",
                          "the slices are sheared by " + mm(angle, 3) + " deg (gantry tilt): "
                          "they drift " + mm(driftMm, 3) + " mm in-plane over the stack; each "
                          "slice was shifted in-plane (linear interpolation) onto an "
                          "orthogonal grid"});
  }
  return p;
}

}  // namespace

SliceLayout SliceGeometry::plan(const std::vector<const DicomFrame*>& frames,
                                const std::vector<const DicomFile*>& files, bool positioned) {
  SliceLayout out;
  if (frames.empty()) return out;
  const DicomFrame& f0 = *frames.front();
  const DicomFile& file0 = *files.front();

  if (!positioned) {
    SlicePlan p;
    ImageGeometry& g = p.geometry;
    Vec3 r{1, 0, 0}, c{0, 1, 0}, n{0, 0, 1};
    if (f0.hasOrientation) axesOf(f0.orientation, &r, &c, &n);
    setDirection(&g, r, c, n);
    if (file0.hasFirstFramePosition) g.origin = file0.firstFramePosition;
    const bool stackSpacing = file0.numberOfFrames > 1 && file0.spacingBetweenSlices > 0;
    g.spacing = {f0.pixelSpacing[1], f0.pixelSpacing[0],
                 stackSpacing ? file0.spacingBetweenSlices : 1.0};
    g.dims = {file0.columns, file0.rows, static_cast<int>(frames.size())};
    p.slots.resize(frames.size());
    std::iota(p.slots.begin(), p.slots.end(), 0);
    const bool described = stackSpacing && file0.hasFirstFramePosition && f0.hasOrientation;
    if (!described)
      p.warnings.push_back(
          {"no-geometry", std::string("the images carry no ImagePositionPatient per frame: ") +
                              std::to_string(frames.size()) + " frame(s) stacked in file order " +
                              "at " + mm(g.spacing[2]) + " mm, pixel spacing " +
                              (f0.hasPixelSpacing ? mm(g.spacing[0]) + " x " + mm(g.spacing[1]) + " mm"
                                                  : std::string("unknown (1 mm assumed)")) +
                              "; coordinates are not patient positions"});
    out.plans.push_back(std::move(p));
    return out;
  }

  Vec3 r, c, n;
  axesOf(f0.orientation, &r, &c, &n);
  std::vector<double> proj(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) proj[i] = dot(frames[i]->position, n);
  std::vector<int> order(frames.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (proj[ua] != proj[ub]) return proj[ua] < proj[ub];
    return frames[ua]->instanceNumber < frames[ub]->instanceNumber;
  });

  // Duplicates: keep the first of each position (ties were ordered by InstanceNumber).
  std::vector<int> unique;
  std::vector<std::string> dropped;
  for (int i : order) {
    if (!unique.empty() &&
        proj[static_cast<std::size_t>(i)] - proj[static_cast<std::size_t>(unique.back())] <
            SeriesGrouper::kSamePositionMm) {
      dropped.push_back(fileName(files[static_cast<std::size_t>(i)]) +
                        (files[static_cast<std::size_t>(i)]->numberOfFrames > 1
                             ? " frame " + std::to_string(frames[static_cast<std::size_t>(i)]->frameIndex + 1)
                             : std::string()));
      continue;
    }
    unique.push_back(i);
  }

  // Runs of regular spacing (missing slices allowed).
  std::vector<std::vector<int>> runs{{unique.front()}};
  double ref = 0;
  std::vector<double> steps;
  for (std::size_t i = 1; i < unique.size(); ++i)
    steps.push_back(proj[static_cast<std::size_t>(unique[i])] - proj[static_cast<std::size_t>(unique[i - 1])]);
  for (std::size_t i = 1; i < unique.size(); ++i) {
    if (runs.back().size() == 1) ref = localStep(steps, i - 1);
    if (!fitsRun(steps[i - 1], ref)) runs.emplace_back();
    runs.back().push_back(unique[i]);
  }

  std::vector<std::vector<int>> kept;
  for (auto& run : runs) {
    if (run.size() == 1 && runs.size() > 1) {
      out.leftAlone.push_back("the slice in " + fileName(files[static_cast<std::size_t>(run.front())]) +
                              " is separated from the others by an irregular gap");
      ++out.leftAloneFrames;
      continue;
    }
    kept.push_back(run);
  }
  for (std::size_t k = 0; k < kept.size(); ++k) {
    SlicePlan p = planRun(frames, files, kept[k], proj, r, c, n);
    if (!dropped.empty()) {
      std::string list;
      for (std::size_t d = 0; d < dropped.size() && d < 3; ++d) list += (d ? ", " : "") + dropped[d];
      if (dropped.size() > 3) list += ", ...";
      p.warnings.push_back({"duplicate-position",
                            std::to_string(dropped.size()) + " image(s) repeat the position of "
                            "another slice and were left out (" + list + ")"});
    }
    if (kept.size() > 1)
      p.warnings.push_back({"irregular-spacing",
                            "the slice spacing changes within the series by more than " +
                                mm(kRegularTolerance * 100, 3) + " %; it was split into " +
                                std::to_string(kept.size()) + " volumes of regular spacing, this "
                                "is part " + std::to_string(k + 1)});
    out.plans.push_back(std::move(p));
  }
  (void)file0;
  return out;
}

}  // namespace fivrs::dicom
