#include "SynthSeries.h"

#include <QtTest>

namespace fivrs::test {

bool writeSeries(const std::string& dir, SynthImage img, const std::vector<std::array<double, 3>>& positions,
                 int xfer, const std::string& prefix) {
  for (std::size_t k = 0; k < positions.size(); ++k) {
    img.position = positions[k];
    img.instanceNumber = static_cast<int>(k + 1);
    const int kk = static_cast<int>(k);
    img.value = [kk](int i, int j, int) { return i + 10 * j + 100 * kk; };
    std::string error;
    if (!writeImage(img, dir + "/" + prefix + std::to_string(k) + ".dcm", xfer, false, &error)) {
      QTest::qFail(error.c_str(), __FILE__, __LINE__);
      return false;
    }
  }
  return true;
}

std::vector<std::array<double, 3>> axialStack(int n, double step, double z0) {
  std::vector<std::array<double, 3>> p;
  for (int k = 0; k < n; ++k) p.push_back({-2.0, 3.0, z0 + k * step});
  return p;
}

bool sliceHolds(const Dataset& d, int k, int source) {
  const ImageGeometry& g = d.geometry();
  for (int j = 0; j < g.dims[1]; ++j)
    for (int i = 0; i < g.dims[0]; ++i)
      if (d.image->valueAt(i, j, k) != i + 10 * j + 100 * source) return false;
  return true;
}

const RejectedInput* findRejected(const LoadResult& r, const std::string& needle) {
  for (const RejectedInput& x : r.rejected)
    if (x.reason.find(needle) != std::string::npos || x.id.find(needle) != std::string::npos) return &x;
  return nullptr;
}

}  // namespace fivrs::test
