#include "TemporalBoneAnatomy.h"

#include <cmath>

namespace fivrs::demo {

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

}  // namespace fivrs::demo
