// The procedural temporal-bone phantom: URI parsing, grid, segment table, CT/label consistency,
// determinism, and that its anatomy is defined in millimetres (same at 0.2 and 0.1 mm voxels).
#include <QtTest>

#include <cctype>
#include <cmath>
#include <set>
#include <vector>

#include "io/DemoTemporalBone.h"

using namespace fivrs;

namespace {

int labelOf(const Dataset& d, const std::string& name) {
  for (const Segment& s : d.segmentation->segments())
    if (s.name == name) return s.labelValue;
  return -1;
}
const Segment* segmentNamed(const Dataset& d, const std::string& name) {
  for (const Segment& s : d.segmentation->segments())
    if (s.name == name) return &s;
  return nullptr;
}

// Mean HU over the voxels carrying a label (NaN when there are none).
double meanHu(const Dataset& d, int label) {
  const int16_t* hu = d.image->data<int16_t>();
  const uint8_t* lab = d.segmentation->layer(0).data<uint8_t>();
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < d.image->voxelCount(); ++v)
    if (lab[v] == label) sum += hu[v], ++n;
  return n ? sum / n : std::nan("");
}

// Size of the 26-connected component of `label` that contains its first voxel, and the label's
// total voxel count.
std::pair<std::size_t, std::size_t> largestFromFirst(const Dataset& d, int label) {
  const ImageGeometry& g = d.geometry();
  const uint8_t* lab = d.segmentation->layer(0).data<uint8_t>();
  const std::size_t n = g.voxelCount();
  std::size_t total = 0, first = n;
  for (std::size_t v = 0; v < n; ++v)
    if (lab[v] == label) {
      if (first == n) first = v;
      ++total;
    }
  if (total == 0) return {0, 0};
  std::vector<uint8_t> seen(n, 0);
  std::vector<std::size_t> stack{first};
  seen[first] = 1;
  std::size_t reached = 0;
  const int nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    ++reached;
    const int i = static_cast<int>(v % nx), j = static_cast<int>((v / nx) % ny),
              k = static_cast<int>(v / (static_cast<std::size_t>(nx) * ny));
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj, c = k + dk;
          if (a < 0 || b < 0 || c < 0 || a >= nx || b >= ny || c >= nz) continue;
          const std::size_t w = g.linearIndex(a, b, c);
          if (!seen[w] && lab[w] == label) seen[w] = 1, stack.push_back(w);
        }
  }
  return {reached, total};
}

}  // namespace

class TestDemoTemporalBone : public QObject {
  Q_OBJECT
  std::shared_ptr<Dataset> d02_, d01_;

 private slots:
  void initTestCase() {
    QElapsedTimer t;
    t.start();
    d02_ = makeDemoTemporalBone(DemoOptions{0.2});
    const qint64 ms02 = t.restart();
    d01_ = makeDemoTemporalBone(DemoOptions{0.1});
    const qint64 ms01 = t.elapsed();
    qInfo("generation: %lld ms at 0.2 mm, %lld ms at 0.1 mm", ms02, ms01);
    QVERIFY(d02_ && d02_->image && d02_->segmentation);
    QVERIFY(d01_ && d01_->image && d01_->segmentation);
  }

  void parsesUris() {
    QVERIFY(isDemoUri("demo:temporal-bone"));
    QVERIFY(isDemoUri("demo:whatever"));
    QVERIFY(!isDemoUri("/data/demo:x.nrrd"));
    QVERIFY(!isDemoUri("temporal-bone"));

    DemoOptions o;
    std::string err;
    QVERIFY(parseDemoUri("demo:temporal-bone", &o, &err));
    QCOMPARE(o.spacingMm, 0.2);
    QVERIFY(parseDemoUri("demo:temporal-bone?spacing=0.1", &o, &err));
    QCOMPARE(o.spacingMm, 0.1);
    QVERIFY(parseDemoUri("demo:temporal-bone?spacing=1", &o, &err));
    QCOMPARE(o.spacingMm, 1.0);
    QVERIFY(parseDemoUri("demo:temporal-bone?spacing=0.05", &o, nullptr));
    QCOMPARE(o.spacingMm, 0.05);

    for (const char* bad : {"demo:temporal-bone?spacing=2", "demo:temporal-bone?spacing=0.01",
                            "demo:temporal-bone?spacing=abc", "demo:temporal-bone?spacing=",
                            "demo:temporal-bone?spacing=0.1mm", "demo:temporal-bone?spacing=nan"}) {
      o.spacingMm = 0.3;
      err.clear();
      QVERIFY2(!parseDemoUri(bad, &o, &err), bad);
      QCOMPARE(err, std::string("spacing must be between 0.05 and 1 mm"));
      QCOMPARE(o.spacingMm, 0.3);  // untouched on failure
    }
    QVERIFY(!parseDemoUri("demo:x", &o, &err));
    QCOMPARE(err, std::string("unknown demo 'x': use demo:temporal-bone"));
    QVERIFY(!parseDemoUri("demo:temporal-bone?size=3", &o, &err));
    QVERIFY(err.find("size") != std::string::npos);
    QVERIFY(!parseDemoUri("file.nrrd", &o, &err));
    QVERIFY(!err.empty());

    QCOMPARE(demoUri(DemoOptions{}), std::string("demo:temporal-bone"));
    QCOMPARE(demoUri(DemoOptions{0.1}), std::string("demo:temporal-bone?spacing=0.1"));
  }

  void datasetFields() {
    const Dataset& d = *d02_;
    QCOMPARE(d.id, std::string("demo:temporal-bone"));
    QCOMPARE(d.name, std::string("Demo temporal bone"));
    QCOMPARE(d.description, std::string("Procedural temporal-bone phantom (0.2 mm)"));
    QCOMPARE(d.modality, std::string("CT"));
    QCOMPARE(d.format, std::string("demo"));
    QCOMPARE(d.sourcePath, std::string("demo:temporal-bone"));
    QCOMPARE(d01_->description, std::string("Procedural temporal-bone phantom (0.1 mm)"));
    QCOMPARE(d01_->sourcePath, std::string("demo:temporal-bone?spacing=0.1"));
    QVERIFY(d.image->scalarType() == ScalarType::Int16);
    QCOMPARE(d.segmentation->layerCount(), 1);
    QVERIFY(d.segmentation->layer(0).scalarType() == ScalarType::UInt8);
    QVERIFY(d.hasSegments());
  }

  void grid_data() {
    QTest::addColumn<double>("spacing");
    QTest::addColumn<int>("dims");
    QTest::newRow("0.2 mm") << 0.2 << 200;
    QTest::newRow("0.1 mm") << 0.1 << 400;
  }
  void grid() {
    QFETCH(double, spacing);
    QFETCH(int, dims);
    const Dataset& d = spacing == 0.2 ? *d02_ : *d01_;
    const ImageGeometry& g = d.geometry();
    QCOMPARE(g.dims, (Index3{dims, dims, dims}));
    for (int a = 0; a < 3; ++a) {
      QCOMPARE(g.spacing[a], spacing);
      QVERIFY(std::abs(g.origin[a] + (dims - 1) * spacing / 2) < 1e-9);
      QVERIFY(std::abs(g.center()[a]) < 1e-9);
    }
    QCOMPARE(g.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    QVERIFY(d.segmentation->geometry().sameGrid(g));
    QVERIFY(d.segmentation->layer(0).geometry().sameGrid(g));
    QCOMPARE(d.image->bytes().size(), g.voxelCount() * 2);
  }

  void segmentTable() {
    const auto& segs = d02_->segmentation->segments();
    QVERIFY(segs.size() >= 7);
    std::string names;
    std::set<int> labels;
    for (const Segment& s : segs) {
      std::string n = s.name;
      for (char& c : n) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      names += n + " ";
      QVERIFY(s.labelValue >= 1 && s.labelValue <= 255);
      QVERIFY2(labels.insert(s.labelValue).second, s.name.c_str());
      QCOMPARE(s.layer, 0);
      for (double c : {s.color.r, s.color.g, s.color.b}) QVERIFY(c >= 0.0 && c <= 1.0);
      QCOMPARE(s.critical, isCriticalByDefault(s.name));
      QVERIFY(s.hardness > 0.0 && s.hardness <= 1.0);
      QVERIFY(!s.id.empty());
    }
    for (const char* key : {"facial", "sinus", "cochlea", "canal"})
      QVERIFY2(names.find(key) != std::string::npos, key);
    for (const char* n : {"Bone", "Facial_Nerve", "EAC", "Sigmoid_Sinus", "Cochlea",
                          "Semicircular_Canals", "Chorda_Tympani", "Incus", "Malleus", "Stapes",
                          "ICA", "Dura_Tegmen"})
      QVERIFY2(segmentNamed(*d02_, n), n);
    QVERIFY(segmentNamed(*d02_, "Facial_Nerve")->critical);
    QVERIFY(segmentNamed(*d02_, "Sigmoid_Sinus")->critical);
    QVERIFY(!segmentNamed(*d02_, "Bone")->critical);
    QVERIFY(!segmentNamed(*d02_, "EAC")->critical);
    QCOMPARE(segmentNamed(*d02_, "Bone")->hardness, 1.0);
    QVERIFY(segmentNamed(*d02_, "Facial_Nerve")->hardness < 0.5);
    // FIVRS colour table values (labels.json) for names that exist there.
    const Color facial{244 / 255.0, 214 / 255.0, 49 / 255.0}, bone{1.0, 249 / 255.0, 219 / 255.0};
    QCOMPARE(segmentNamed(*d02_, "Facial_Nerve")->color, facial);
    QCOMPARE(segmentNamed(*d02_, "Bone")->color, bone);
  }

  void everySegmentHasVoxels() {
    for (const auto& d : {d02_, d01_}) {
      const auto counts = d->segmentation->voxelCounts();
      const auto& segs = d->segmentation->segments();
      for (std::size_t s = 0; s < segs.size(); ++s) {
        if (d == d02_)
          qInfo("%-20s label %2d: %8zu voxels", segs[s].name.c_str(), segs[s].labelValue,
                counts[s]);
        QVERIFY2(counts[s] > 0, segs[s].name.c_str());
      }
    }
  }

  void deterministic() {
    const auto again = makeDemoTemporalBone(DemoOptions{0.2});
    QVERIFY(again->image->bytes() == d02_->image->bytes());
    QVERIFY(again->segmentation->layer(0).bytes() == d02_->segmentation->layer(0).bytes());
  }

  void ctMatchesLabels() {
    for (const auto& d : {d02_, d01_}) {
      const double bone = meanHu(*d, labelOf(*d, "Bone"));
      const double eac = meanHu(*d, labelOf(*d, "EAC"));
      const double nerve = meanHu(*d, labelOf(*d, "Facial_Nerve"));
      const double sinus = meanHu(*d, labelOf(*d, "Sigmoid_Sinus"));
      const double ossicle = meanHu(*d, labelOf(*d, "Incus"));
      qInfo("mean HU: bone %.0f, EAC %.0f, facial nerve %.0f, sinus %.0f, incus %.0f", bone, eac,
            nerve, sinus, ossicle);
      QVERIFY(bone > 500);
      QVERIFY(eac < -500);
      QVERIFY(nerve > -100 && nerve < 200);
      QVERIFY(sinus > -100 && sinus < 200);
      QVERIFY(ossicle > 1000);
      const auto range = d->image->range();
      QVERIFY(range.first >= -1024 && range.second <= 3071);
    }
    // Air cells: unlabelled voxels inside the posterior-lateral mastoid are air.
    const Dataset& d = *d02_;
    const ImageGeometry& g = d.geometry();
    const int16_t* hu = d.image->data<int16_t>();
    const uint8_t* lab = d.segmentation->layer(0).data<uint8_t>();
    const Index3 lo = g.physicalToNearestIndex({-12, 3, -12});
    const Index3 hi = g.physicalToNearestIndex({-4, 14, 4});
    double sum = 0;
    std::size_t air = 0, all = 0;
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const std::size_t v = g.linearIndex(i, j, k);
          ++all;
          if (lab[v] == 0) sum += hu[v], ++air;
        }
    qInfo("mastoid air cells: %.0f %% of the mastoid box, mean %.0f HU", 100.0 * air / all,
          sum / air);
    QVERIFY(air > all / 20);  // pneumatized
    QVERIFY(air < all / 2);   // but still bone
    QVERIFY(sum / air < -500);
  }

  void anatomyIsInMillimetres() {
    const auto volume = [](const Dataset& d, const char* name) {
      const auto counts = d.segmentation->voxelCounts();
      const auto& segs = d.segmentation->segments();
      for (std::size_t s = 0; s < segs.size(); ++s)
        if (segs[s].name == name) return counts[s] * d.geometry().voxelVolumeMm3();
      return 0.0;
    };
    for (const char* name : {"Facial_Nerve", "Cochlea", "Semicircular_Canals", "Bone"}) {
      const double a = volume(*d02_, name), b = volume(*d01_, name);
      qInfo("%s: %.1f mm3 at 0.2 mm, %.1f mm3 at 0.1 mm", name, a, b);
      QVERIFY2(a > 0 && std::abs(a / b - 1.0) < 0.15, name);
    }
  }

  void facialNerveIsConnected() {
    for (const auto& d : {d02_, d01_}) {
      const auto [reached, total] = largestFromFirst(*d, labelOf(*d, "Facial_Nerve"));
      qInfo("facial nerve: %zu of %zu voxels connected", reached, total);
      QVERIFY(total > 0);
      QVERIFY(reached > 0.95 * total);
    }
  }
};

QTEST_GUILESS_MAIN(TestDemoTemporalBone)
#include "test_demo_temporal_bone.moc"
