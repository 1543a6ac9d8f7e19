#include "SliceImager.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fivrs {

const char* orientationName(SliceOrientation o) {
  switch (o) {
    case SliceOrientation::Axial: return "Axial";
    case SliceOrientation::Coronal: return "Coronal";
    case SliceOrientation::Sagittal: return "Sagittal";
  }
  return "";
}

namespace {
// The index axis whose direction is closest to patient axis `patientAxis`, and the sign of it.
int indexAxisAlong(const ImageGeometry& g, int patientAxis, bool* negative) {
  int best = 0;
  double bestAbs = -1.0;
  for (int c = 0; c < 3; ++c) {
    const double v = g.direction[patientAxis * 3 + c];
    if (std::abs(v) > bestAbs) {
      bestAbs = std::abs(v);
      best = c;
      *negative = v < 0;
    }
  }
  return best;
}
}  // namespace

SliceAxes SliceAxes::forOrientation(SliceOrientation o, const ImageGeometry& g) {
  // Screen axes in LPS: (patient axis, +1 if the screen axis runs along +LPS).
  // Axial: right = +L (x), down = +P (y). Coronal: right = +L, down = -S. Sagittal: right = +P, down = -S.
  int hAxis = 0, vAxis = 1, nAxis = 2;
  bool hPlus = true, vPlus = true;
  switch (o) {
    case SliceOrientation::Axial: hAxis = 0; vAxis = 1; nAxis = 2; hPlus = true; vPlus = true; break;
    case SliceOrientation::Coronal: hAxis = 0; vAxis = 2; nAxis = 1; hPlus = true; vPlus = false; break;
    case SliceOrientation::Sagittal: hAxis = 1; vAxis = 2; nAxis = 0; hPlus = true; vPlus = false; break;
  }
  SliceAxes a;
  bool hNeg = false, vNeg = false, nNeg = false;
  a.horizontal = indexAxisAlong(g, hAxis, &hNeg);
  a.vertical = indexAxisAlong(g, vAxis, &vNeg);
  a.normal = indexAxisAlong(g, nAxis, &nNeg);
  // A strongly oblique grid can map two screen axes to one index axis: fall back to the
  // remaining axes so the three stay a permutation.
  if (a.vertical == a.horizontal) a.vertical = (a.horizontal + 1) % 3;
  if (a.normal == a.horizontal || a.normal == a.vertical) a.normal = 3 - a.horizontal - a.vertical;
  a.flipHorizontal = hNeg == hPlus;
  a.flipVertical = vNeg == vPlus;
  a.flipNormal = nNeg;
  return a;
}

Index3 SliceAxes::voxelAt(const ImageGeometry& g, int x, int y, int slice) const {
  Index3 ijk{0, 0, 0};
  ijk[horizontal] = flipHorizontal ? g.dims[horizontal] - 1 - x : x;
  ijk[vertical] = flipVertical ? g.dims[vertical] - 1 - y : y;
  ijk[normal] = slice;
  return ijk;
}

void SliceAxes::pixelOf(const ImageGeometry& g, const Index3& ijk, int* x, int* y, int* slice) const {
  *x = flipHorizontal ? g.dims[horizontal] - 1 - ijk[horizontal] : ijk[horizontal];
  *y = flipVertical ? g.dims[vertical] - 1 - ijk[vertical] : ijk[vertical];
  *slice = ijk[normal];
}

namespace {
struct OverlayColor {
  bool visible = false;
  std::array<double, 3> rgb{0, 0, 0};
  double fillAlpha = 0, outlineAlpha = 0;
};

inline uint32_t blend(uint32_t under, const OverlayColor& c, double alpha) {
  const double r = ((under >> 16) & 0xff) * (1 - alpha) + c.rgb[0] * 255.0 * alpha;
  const double gr = ((under >> 8) & 0xff) * (1 - alpha) + c.rgb[1] * 255.0 * alpha;
  const double b = (under & 0xff) * (1 - alpha) + c.rgb[2] * 255.0 * alpha;
  return 0xff000000u | (uint32_t(r + 0.5) << 16) | (uint32_t(gr + 0.5) << 8) | uint32_t(b + 0.5);
}

// Pixel steps in the volume's linear voxel index, so the inner loops are additions.
struct SliceWalk {
  std::ptrdiff_t base = 0, dx = 0, dy = 0;
  SliceWalk(const ImageGeometry& g, const SliceAxes& a, int slice) {
    const std::array<std::ptrdiff_t, 3> stride{1, g.dims[0], std::ptrdiff_t(g.dims[0]) * g.dims[1]};
    const Index3 origin = a.voxelAt(g, 0, 0, slice);
    base = origin[0] * stride[0] + origin[1] * stride[1] + origin[2] * stride[2];
    dx = a.flipHorizontal ? -stride[a.horizontal] : stride[a.horizontal];
    dy = a.flipVertical ? -stride[a.vertical] : stride[a.vertical];
  }
  std::ptrdiff_t at(int x, int y) const { return base + x * dx + y * dy; }
};

template <typename T>
void windowIntensities(const T* voxels, const SliceWalk& walk, int w, int h, WindowLevel wl,
                       uint32_t* out) {
  const double lo = wl.level - wl.window / 2.0;
  const double scale = 255.0 / std::max(wl.window, 1e-6);
  for (int y = 0; y < h; ++y) {
    std::ptrdiff_t n = walk.at(0, y);
    for (int x = 0; x < w; ++x, n += walk.dx) {
      const double g = std::clamp((static_cast<double>(voxels[n]) - lo) * scale, 0.0, 255.0);
      const uint32_t v = static_cast<uint32_t>(g + 0.5);
      *out++ = 0xff000000u | (v << 16) | (v << 8) | v;
    }
  }
}
}  // namespace

SliceImage SliceImager::render(const Dataset& dataset, const SliceAxes& axes, int slice,
                               const SliceDisplaySettings& display) {
  const ImageGeometry& g = dataset.geometry();
  SliceImage img;
  img.width = axes.width(g);
  img.height = axes.height(g);
  img.pixelWidthMm = g.spacing[axes.horizontal];
  img.pixelHeightMm = g.spacing[axes.vertical];
  if (img.width <= 0 || img.height <= 0 || slice < 0 || slice >= axes.sliceCount(g)) {
    img.argb.assign(static_cast<std::size_t>(std::max(img.width, 0)) * std::max(img.height, 0), 0xff000000u);
    return img;
  }
  img.argb.resize(static_cast<std::size_t>(img.width) * img.height);
  const SliceWalk walk(g, axes, slice);
  const Segmentation* seg = dataset.segmentation.get();
  // A label file (seg.nrrd, FIVRS stack) has no intensities: its image IS label layer 0, and
  // label numbers shown as grey would only confuse. Draw the labels over black.
  const bool imageIsLabels = seg && seg->layerCount() > 0 && seg->layerPtr(0) == dataset.image;
  if (imageIsLabels) {
    std::fill(img.argb.begin(), img.argb.end(), 0xff000000u);
  } else {
    dispatchScalars(*dataset.image, [&](const auto* voxels) {
      windowIntensities(voxels, walk, img.width, img.height, display.windowLevel.get(), img.argb.data());
    });
  }

  const bool fill = display.overlayFill.get(), outline = display.overlayOutline.get();
  if (!seg || !seg->geometry().sameGrid(g) || (!fill && !outline)) return img;
  for (int l = 0; l < seg->layerCount(); ++l) {
    std::array<OverlayColor, 256> lut{};
    bool any = false;
    for (const Segment& s : seg->segments()) {
      if (s.layer != l || s.labelValue <= 0 || s.labelValue > 255 || !s.visible2D) continue;
      OverlayColor& c = lut[static_cast<std::size_t>(s.labelValue)];
      c.visible = true;
      c.rgb = {s.color.r, s.color.g, s.color.b};
      c.fillAlpha = fill ? std::clamp(display.overlayOpacity.get() * s.opacity, 0.0, 1.0) : 0.0;
      c.outlineAlpha = outline ? std::clamp(s.opacity, 0.0, 1.0) : 0.0;
      any = true;
    }
    if (!any) continue;
    const uint8_t* labels = seg->layer(l).data<uint8_t>();
    // Drilled voxels (less than half their material left) show as background.
    const uint8_t* occ = dataset.occupancy && dataset.occupancy->geometry().dims == g.dims
                             ? dataset.occupancy->data<uint8_t>() : nullptr;
    auto labelAt = [&](int x, int y) {
      const std::ptrdiff_t n = walk.at(x, y);
      return occ && occ[n] < 128 ? uint8_t(0) : labels[n];
    };
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        const uint8_t v = labelAt(x, y);
        const OverlayColor& c = lut[v];
        if (!c.visible) continue;
        // Outline: a labelled pixel with a 4-neighbour of another label (or the slice edge).
        const bool edge = x == 0 || y == 0 || x == img.width - 1 || y == img.height - 1 ||
                          labelAt(x - 1, y) != v || labelAt(x + 1, y) != v ||
                          labelAt(x, y - 1) != v || labelAt(x, y + 1) != v;
        const double alpha = edge && c.outlineAlpha > 0 ? c.outlineAlpha : c.fillAlpha;
        if (alpha <= 0) continue;
        uint32_t& px = img.argb[static_cast<std::size_t>(y) * img.width + x];
        px = blend(px, c, alpha);
      }
    }
  }
  return img;
}

}  // namespace fivrs
