// The final-product score's arithmetic on masks whose answer is known by counting: removal
// fractions over three sessions, Dice 1 for the expert cavity itself, a half-overlapping cavity,
// the outside volume as voxels x voxel volume on an anisotropic grid, and the JSON keys.
#include <QtTest>

#include <cmath>

#include <nlohmann/json.hpp>

#include "sim/metrics/FinalProduct.h"

using namespace fivrs;
using namespace fivrs::sim;

namespace {

// 4 x 4 x 4 voxels of 0.5 x 0.25 x 2 mm: a voxel is 0.25 mm^3.
ImageGeometry grid() {
  ImageGeometry g;
  g.dims = {4, 4, 4};
  g.spacing = {0.5, 0.25, 2.0};
  return g;
}

// Voxels with lo <= i <= hi (every j, k): a slab of 16 voxels per i.
std::vector<uint8_t> slab(const ImageGeometry& g, int lo, int hi) {
  std::vector<uint8_t> m(g.voxelCount(), 0);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = lo; i <= hi; ++i) m[g.linearIndex(i, j, k)] = 1;
  return m;
}

}  // namespace

class TestFinalProduct : public QObject {
  Q_OBJECT
 private slots:
  void fractionsCountTheSessionsThatRemovedEachVoxel() {
    const ImageGeometry g = grid();
    RemovalFrequency f(g);
    QCOMPARE(f.fractions(), std::vector<float>(g.voxelCount(), 0.0f));
    f.add(slab(g, 0, 2));  // i = 0..2
    f.add(slab(g, 1, 2));  // i = 1..2
    std::vector<uint8_t> third = slab(g, 2, 2);
    third[g.linearIndex(3, 0, 0)] = 7;  // any non-zero byte is removed
    f.add(third);
    QCOMPARE(f.sessions(), std::size_t(3));
    const std::vector<float> fr = f.fractions();
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j) {
        QCOMPARE(fr[g.linearIndex(0, j, k)], 1.0f / 3.0f);
        QCOMPARE(fr[g.linearIndex(1, j, k)], 2.0f / 3.0f);
        QCOMPARE(fr[g.linearIndex(2, j, k)], 1.0f);
        QCOMPARE(fr[g.linearIndex(3, j, k)], j == 0 && k == 0 ? 1.0f / 3.0f : 0.0f);
      }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, f.add(std::vector<uint8_t>(5, 1)));
    QCOMPARE(f.sessions(), std::size_t(3));
  }

  void countsStopAt65535Sessions() {
    ImageGeometry one;
    one.dims = {1, 1, 1};
    RemovalFrequency f(one);
    for (int n = 0; n < 65535; ++n) f.add({uint8_t(n % 2)});
    QCOMPARE(f.fractions()[0], float(32767.0 / 65535.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, f.add({1}));
  }

  void theExpertCavityItselfScoresDiceOne() {
    const ImageGeometry g = grid();
    RemovalFrequency f(g);
    f.add(slab(g, 0, 1));
    f.add(slab(g, 0, 1));
    f.add(slab(g, 0, 3));  // voxels only one of three removed stay outside the cavity
    const FinalProductScore s = scoreCavity(slab(g, 0, 1), f.fractions(), g);
    QCOMPARE(s.dice, 1.0);
    QCOMPARE(s.removedOutsideMm3, 0.0);
    QCOMPARE(s.expertVolumeMm3, 32 * 0.25);
  }

  void halfOverlappingCavity() {
    const ImageGeometry g = grid();
    RemovalFrequency f(g);
    f.add(slab(g, 0, 1));  // the expert cavity: i = 0..1, 32 voxels
    // Removed i = 1..2: 16 voxels inside, 16 outside. Dice = 2 * 16 / (32 + 32).
    const FinalProductScore s = scoreCavity(slab(g, 1, 2), f.fractions(), g);
    QCOMPARE(s.dice, 0.5);
    QCOMPARE(s.removedOutsideMm3, 16 * 0.25);
    QCOMPARE(s.expertVolumeMm3, 32 * 0.25);
    // A third of the cavity's size, all outside it: Dice 0, everything outside.
    const FinalProductScore out = scoreCavity(slab(g, 3, 3), f.fractions(), g);
    QCOMPARE(out.dice, 0.0);
    QCOMPARE(out.removedOutsideMm3, 16 * 0.25);
  }

  void halfTheExpertsIsEnough() {
    const ImageGeometry g = grid();
    RemovalFrequency f(g);
    f.add(slab(g, 0, 1));
    f.add(slab(g, 0, 0));  // i = 1 removed by one of two: 0.5, inside the cavity
    QCOMPARE(scoreCavity(slab(g, 0, 1), f.fractions(), g).dice, 1.0);
  }

  void nothingRemovedAnywhereHasNoDice() {
    const ImageGeometry g = grid();
    RemovalFrequency f(g);
    f.add(std::vector<uint8_t>(g.voxelCount(), 0));
    const FinalProductScore s = scoreCavity(std::vector<uint8_t>(g.voxelCount(), 0), f.fractions(), g);
    QVERIFY(std::isnan(s.dice));
    const nlohmann::json j = nlohmann::json::parse(s.toJson());
    QVERIFY(j["dice"].is_null());
    QCOMPARE(j["expert_volume_mm3"].get<double>(), 0.0);
  }

  void jsonHasTheContractsKeys() {
    FinalProductScore s;
    s.dice = 0.75;
    s.removedOutsideMm3 = 1.5;
    s.expertVolumeMm3 = 12;
    s.closestCriticalMm = {{"Facial nerve", 0.4}, {"Sigmoid sinus", -0.2}};
    const nlohmann::json j = nlohmann::json::parse(s.toJson());
    QCOMPARE(j.size(), std::size_t(4));  // no "notes" without notes
    QCOMPARE(j["dice"].get<double>(), 0.75);
    QCOMPARE(j["removed_outside_mm3"].get<double>(), 1.5);
    QCOMPARE(j["expert_volume_mm3"].get<double>(), 12.0);
    QCOMPARE(j["closest_critical_mm"]["Facial nerve"].get<double>(), 0.4);
    QCOMPARE(j["closest_critical_mm"]["Sigmoid sinus"].get<double>(), -0.2);
    s.notes.push_back("Chorda: left out");
    QCOMPARE(nlohmann::json::parse(s.toJson())["notes"][0].get<std::string>(), std::string("Chorda: left out"));
  }

  void masksOfAnotherGridAreRefused() {
    const ImageGeometry g = grid();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             scoreCavity(std::vector<uint8_t>(3, 0), std::vector<float>(g.voxelCount(), 0), g));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             scoreCavity(std::vector<uint8_t>(g.voxelCount(), 0), std::vector<float>(3, 0), g));
  }
};

QTEST_GUILESS_MAIN(TestFinalProduct)
#include "test_final_product.moc"
