#include "SurfaceFieldBuilder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>

namespace fivrs {

namespace {

// Runs f(0..count-1) on the machine's cores. Whole-volume packs of 512^3 take seconds on one core;
// small drill boxes stay on the calling thread (starting threads would cost more than the work).
template <typename F> void parallelFor(int count, std::size_t work, F&& f) {
  const unsigned cores = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  if (cores == 1 || count < 2 || work < (1u << 21)) {
    for (int i = 0; i < count; ++i) f(i);
    return;
  }
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < cores; ++t)
    threads.emplace_back([&, t] {
      for (int i = static_cast<int>(t); i < count; i += static_cast<int>(cores)) f(i);
    });
  for (auto& th : threads) th.join();
}

// Per-axis weights of the Smoothed filter. Odd N: N ones (offsets -r..r, voxel spaced, exactly
// FIVRS's N^3 neighbourhood). Even N: the N offsets sit half-way between voxels, and a linearly
// interpolated value there is the mean of two voxels, giving 1, 2, ..., 2, 1 over N + 1 voxels.
std::vector<uint32_t> axisWeights(int n) {
  const int r = SurfaceFieldBuilder::smoothingRadius(n);
  std::vector<uint32_t> w(2 * r + 1, n % 2 ? 1u : 2u);
  if (n % 2 == 0) w.front() = w.back() = 1u;
  return w;
}

}  // namespace

std::array<bool, 256> SurfaceFieldBuilder::segmentLabels(const Dataset& dataset) {
  std::array<bool, 256> in{};
  if (!dataset.segmentation) return in;
  const auto& segments = dataset.segmentation->segments();
  for (std::size_t i = 0; i < segments.size(); ++i)
    if (segments[i].labelValue > 0 && segments[i].labelValue < 256) in[std::size_t(renderIndex(i))] = true;
  in[0] = false;
  return in;
}

bool SurfaceFieldBuilder::hasIntensityImage(const Dataset& dataset) {
  if (!dataset.image || dataset.image->voxelCount() == 0 || dataset.modality == "SEG") return false;
  if (dataset.segmentation && dataset.segmentation->layerCount() > 0) {
    // Label files (seg.nrrd, ADF) hand the same Volume to image and layer 0: no byte compare.
    if (dataset.segmentation->layerPtr(0) == dataset.image) return false;
    const Volume& labels = dataset.segmentation->layer(0);
    if (dataset.image->scalarType() == ScalarType::UInt8 && labels.bytes() == dataset.image->bytes())
      return false;  // the label map doubles as the image (ADF / PNG stacks)
  }
  return true;
}

void SurfaceFieldBuilder::clear() {
  dataset_.reset();
  data_.clear();
  data_.shrink_to_fit();
  dims_ = {0, 0, 0};
  hasIntensity_ = false;
}

void SurfaceFieldBuilder::build(std::shared_ptr<const Dataset> dataset, const Options& options) {
  clear();
  options_ = options;
  if (!dataset || !dataset->image || dataset->image->voxelCount() == 0) return;
  dataset_ = std::move(dataset);
  dims_ = dataset_->geometry().dims;
  hasIntensity_ = hasIntensityImage(*dataset_);
  if (hasIntensity_) {
    auto [mn, mx] = dataset_->image->range();
    // CT: pack the HU window that matters (air to dense bone) so 8 bits keep ~16 HU steps.
    if (dataset_->modality == "CT") mn = std::max(mn, -1024.0), mx = std::min(mx, 3071.0);
    lo_ = mn;
    hi_ = mx > mn ? mx : mn + 1.0;
  }
  data_.assign(dataset_->geometry().voxelCount() * kComponents, 0);
  packFields(wholeBox());
  blur(wholeBox());
}

VoxelBox SurfaceFieldBuilder::setOptions(const Options& options) {
  if (options == options_) return {};
  const Options old = options_;
  options_ = options;
  if (empty()) return {};
  if (old.source != options.source || old.labelInField != options.labelInField) packFields(wholeBox());
  blur(wholeBox());
  return wholeBox();
}

VoxelBox SurfaceFieldBuilder::clampToGrid(const VoxelBox& b) const {
  VoxelBox c = b;
  for (int a = 0; a < 3; ++a) {
    c.lo[a] = std::max(c.lo[a], 0);
    c.hi[a] = std::min(c.hi[a], dims_[a] - 1);
  }
  return c;
}

VoxelBox SurfaceFieldBuilder::grow(const VoxelBox& b, int r) const {
  VoxelBox g = b;
  for (int a = 0; a < 3; ++a) g.lo[a] -= r, g.hi[a] += r;
  return clampToGrid(g);
}

VoxelBox SurfaceFieldBuilder::update(const VoxelBox& changed) {
  if (empty()) return {};
  const VoxelBox box = clampToGrid(changed);
  if (box.empty()) return {};
  packFields(box);
  const VoxelBox out = grow(box, smoothingRadius(options_.smoothingN));
  blur(out);
  return out;
}

void SurfaceFieldBuilder::packFields(const VoxelBox& box) {
  const Dataset& d = *dataset_;
  const ImageGeometry& g = d.geometry();
  // Labels and occupancy only count when they share the image grid (a reader guarantees it; a
  // mismatch would index out of bounds, so treat it as "no labels" / "untouched"). Per layer, a
  // table from label value to render index; searched from the last layer down.
  std::vector<const uint8_t*> layers;
  std::vector<std::array<uint8_t, 256>> toRender;
  if (d.segmentation) {
    const auto& segments = d.segmentation->segments();
    for (int l = 0; l < d.segmentation->layerCount(); ++l) {
      if (d.segmentation->layer(l).geometry().dims != g.dims) continue;
      std::array<uint8_t, 256> table{};
      for (std::size_t i = 0; i < segments.size(); ++i)
        if (segments[i].layer == l && segments[i].labelValue > 0 && segments[i].labelValue < 256 &&
            !table[std::size_t(segments[i].labelValue)])
          table[std::size_t(segments[i].labelValue)] = uint8_t(renderIndex(i));
      layers.push_back(d.segmentation->layer(l).data<uint8_t>());
      toRender.push_back(table);
    }
  }
  const int layerCount = int(layers.size());
  const uint8_t* occ = nullptr;
  if (d.occupancy && d.occupancy->geometry().dims == g.dims) occ = d.occupancy->data<uint8_t>();
  const bool labelsSource = options_.source == FieldSource::Labels;
  const auto& inField = options_.labelInField;
  const double scale = 255.0 / (hi_ - lo_), lo = lo_;
  const int rowLength = box.hi[0] - box.lo[0] + 1;
  const int rows = box.hi[1] - box.lo[1] + 1;
  const int slices = box.hi[2] - box.lo[2] + 1;
  parallelFor(slices, box.voxelCount(), [&](int dz) {
    const int k = box.lo[2] + dz;
    for (int dy = 0; dy < rows; ++dy) {
      const std::size_t first = g.linearIndex(box.lo[0], box.lo[1] + dy, k);
      uint8_t* out = data_.data() + first * kComponents;
      for (int x = 0; x < rowLength; ++x, out += kComponents) {
        const std::size_t v = first + x;
        uint8_t label = 0;
        for (int l = layerCount - 1; l >= 0 && !label; --l) label = toRender[std::size_t(l)][layers[std::size_t(l)][v]];
        const uint8_t o = occ ? occ[v] : 255;
        out[kField] = labelsSource ? (inField[label] ? o : 0) : o;
        out[kLabel] = label;
      }
      if (hasIntensity_) {
        uint8_t* dst = data_.data() + first * kComponents + kIntensity;
        dispatchScalars(*d.image, [&](const auto* voxels) {
          for (int x = 0; x < rowLength; ++x)
            dst[x * kComponents] = static_cast<uint8_t>(
                std::clamp(std::lround((double(voxels[first + x]) - lo) * scale), 0L, 255L));
        });
      }
    }
  });
}

void SurfaceFieldBuilder::blur(const VoxelBox& outBox) {
  const VoxelBox out = clampToGrid(outBox);
  if (out.empty()) return;
  const int n = options_.smoothingN;
  const int r = smoothingRadius(n);
  const std::size_t dx = dims_[0], dxy = std::size_t(dims_[0]) * dims_[1];
  auto texel = [&](int i, int j, int k) { return ((std::size_t(k) * dxy) + std::size_t(j) * dx + i) * kComponents; };
  if (r == 0) {
    for (int k = out.lo[2]; k <= out.hi[2]; ++k)
      for (int j = out.lo[1]; j <= out.hi[1]; ++j)
        for (int i = out.lo[0]; i <= out.hi[0]; ++i) {
          const std::size_t t = texel(i, j, k);
          data_[t + kSmoothed] = data_[t + kField];
        }
    return;
  }
  const std::vector<uint32_t> w = axisWeights(n);
  uint64_t axisSum = 0;
  for (uint32_t x : w) axisSum += x;
  const uint64_t divisor = axisSum * axisSum * axisSum;
  const int iy0 = std::max(0, out.lo[1] - r), iy1 = std::min(dims_[1] - 1, out.hi[1] + r);
  const int ox = out.hi[0] - out.lo[0] + 1, oy = out.hi[1] - out.lo[1] + 1;
  const int ny = iy1 - iy0 + 1;
  // Separable passes in z-slabs: the scratch stays a few MB even for a whole 512^3 volume.
  constexpr int kSlab = 16;
  const int slabs = (out.hi[2] - out.lo[2] + kSlab) / kSlab;
  parallelFor(slabs, out.voxelCount(), [&](int s) {
    const int z0 = out.lo[2] + s * kSlab, z1 = std::min(out.hi[2], z0 + kSlab - 1);
    const int iz0 = std::max(0, z0 - r), iz1 = std::min(dims_[2] - 1, z1 + r);
    const int nz = iz1 - iz0 + 1;
    std::vector<uint32_t> tx(std::size_t(nz) * ny * ox), ty(std::size_t(nz) * oy * ox);
    for (int k = iz0; k <= iz1; ++k)
      for (int j = iy0; j <= iy1; ++j) {
        uint32_t* row = &tx[(std::size_t(k - iz0) * ny + (j - iy0)) * ox];
        for (int i = out.lo[0]; i <= out.hi[0]; ++i) {
          uint32_t sum = 0;
          for (int o = -r; o <= r; ++o)
            sum += w[o + r] * data_[texel(std::clamp(i + o, 0, dims_[0] - 1), j, k) + kField];
          row[i - out.lo[0]] = sum;
        }
      }
    for (int k = 0; k < nz; ++k)
      for (int j = out.lo[1]; j <= out.hi[1]; ++j) {
        uint32_t* row = &ty[(std::size_t(k) * oy + (j - out.lo[1])) * ox];
        std::fill(row, row + ox, 0u);
        for (int o = -r; o <= r; ++o) {
          const uint32_t* src = &tx[(std::size_t(k) * ny + (std::clamp(j + o, 0, dims_[1] - 1) - iy0)) * ox];
          for (int i = 0; i < ox; ++i) row[i] += w[o + r] * src[i];
        }
      }
    for (int k = z0; k <= z1; ++k)
      for (int j = out.lo[1]; j <= out.hi[1]; ++j) {
        uint8_t* dst = &data_[texel(out.lo[0], j, k) + kSmoothed];
        for (int i = 0; i < ox; ++i) {
          uint64_t sum = 0;
          for (int o = -r; o <= r; ++o)
            sum += uint64_t(w[o + r]) *
                   ty[(std::size_t(std::clamp(k + o, 0, dims_[2] - 1) - iz0) * oy + (j - out.lo[1])) * ox + i];
          dst[std::size_t(i) * kComponents] = static_cast<uint8_t>((sum + divisor / 2) / divisor);
        }
      }
  });
}

}  // namespace fivrs
