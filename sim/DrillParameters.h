#pragma once
// Everything about the drill's feel that a user or study may tune. Defaults follow a desktop
// haptic device of the Touch / Omni class and a high-speed otologic drill.
#include <cstddef>

#include "ThermalParameters.h"

namespace fivrs::sim {

struct DrillParameters {
  double rateHz = 1000.0;  // haptic rate; the loop is sized for 4 kHz headroom

  // Contact: a spring from the device to the proxy plus damping of the device's motion in contact.
  double stiffnessNPerMm = 0.8;   // Touch: 1.3 N/mm max, Omni: 0.9
  double dampingNsPerMm = 0.002;
  double maxForceN = 4.0;         // the device's maximum; the rendered force is clamped to it

  // Removal: rate = nominal(burr) * speed * min(1, contact force / referenceForce) / hardness.
  double referenceForceN = 1.0;
  // Where a CT lies under the segmentation, a bone voxel's hardness follows its density
  // (BoneDensity.h); off: every voxel of a segment is as hard as the segment.
  bool hardnessFromCt = true;

  // Vibration while the drill runs (FIVRS eq. 2): F = F_collision + n * A sin(2 pi f t).
  double vibrationAmplitudeN = 0.15;
  double vibrationFrequencyHz = 180.0;

  // Shaft: spheres along the drill axis behind the burr, felt but not cutting.
  int shaftSpheres = 8;
  double shaftRadiusMm = 0.5;
  double shaftSpacingMm = 1.0;
  double shaftStiffnessNPerMm = 1.5;

  // Critical structures.
  double criticalMarginMm = 1.0;       // warn when the burr surface comes this close
  double warningHysteresisMm = 0.1;    // and stop warning beyond margin + hysteresis
  bool virtualFixture = false;         // critical voxels cannot be removed
  // A virtual fixture by distance instead of the voxel check: within this distance (mm, burr
  // surface to a critical structure; 0 = off) a spring pushes the device away from the nearest
  // structure, F = stiffness * (distance - d) along the direction from the structure to the
  // burr, before the burr reaches it. Uses the live distance field (CriticalDistanceField.h).
  double distanceFixtureMm = 0.0;
  double distanceFixtureStiffnessNPerMm = 0.6;

  // The instructor paused drilling: the burr does not spin (nothing is removed), while the
  // anatomy is still felt.
  bool paused = false;

  // Heat at the burr and the critical structures' heat warning (ThermalModel.h).
  ThermalParameters thermal;

  int maxUndoStrokes = 32;
  // Voxel entries the undo history keeps over all its strokes, allocated when the session starts
  // (5 bytes each: 40 MB at most, less on a smaller anatomy). The oldest strokes make room; one
  // stroke larger than this (8 M voxels, 8 cm^3 at 0.2 mm) cannot be undone.
  std::size_t undoEntryCapacity = std::size_t(8) << 20;
};

}  // namespace fivrs::sim
