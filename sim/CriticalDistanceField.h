#pragma once
// The live distance from the burr to every critical structure, at haptic rate and at any range
// (CriticalProximity only looks within the warning reach). Per critical segment, a k-d tree over
// the centres of its surface voxels: from outside a structure its nearest voxel is always on its
// surface, and the tree answers in O(log n) with memory for the surface only. A dense distance
// grid would give the same numbers but cost 4 bytes per voxel per structure (half a gigabyte for
// eight structures of a 256^3 anatomy).
//
// Drilling only removes material, and the distance is Euclidean, measured through whatever lies
// between: removing bone never changes it, so the tree built at the start stays valid for the
// whole session. (Removing a critical structure's own voxels is a violation; the distance then
// reads 0 or less, and stays measured to the structure as it was segmented.)
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "MaterialGrid.h"
#include "sim/streams/SimulationOutput.h"

namespace fivrs::sim {

class CriticalDistanceField {
 public:
  struct Nearest {
    double distanceMm = std::numeric_limits<double>::infinity();  // burr surface to the voxel centre
    Vec3 point{0, 0, 0};  // that voxel centre, grid frame
  };

  // Reads the grid's segment codes only (they never change during a session), so a background
  // thread may build it while the simulation drills. Tracks the critical segments in segment-table
  // order, at most DrillState::kMaxCriticalDistances of them.
  explicit CriticalDistanceField(const MaterialGrid& grid);

  // The segment index of each tracked structure, in the order of distances().
  const std::vector<int>& segments() const { return segments_; }

  // Fills out[t] for each tracked structure t: the burr surface's distance (mm) to the nearest
  // voxel centre of that structure (negative inside it). Returns the index t of the nearest, or -1.
  int distances(const Vec3& burrCentreGrid, double burrRadiusMm, float* out) const;
  // The nearest voxel of tracked structure t.
  Nearest nearest(std::size_t t, const Vec3& burrCentreGrid, double burrRadiusMm) const;

 private:
  struct Point {
    float x, y, z;
  };
  // One structure's surface voxels, reordered into an implicit balanced k-d tree: the node of a
  // range [lo, hi) is its middle element, split on axis depth % 3.
  struct Tree {
    std::vector<Point> points;
  };
  static void build(std::vector<Point>& pts, std::size_t lo, std::size_t hi, int depth);
  static void search(const std::vector<Point>& pts, std::size_t lo, std::size_t hi, int depth,
                     const float q[3], float& bestSq, std::size_t& best);

  std::vector<int> segments_;
  std::vector<Tree> trees_;
};

// Whether voxel (i,j,k) of segment code `codes[v]` touches another code or the grid's edge
// (6-neighbourhood): the voxels a structure's distance is measured to.
bool onSegmentSurface(const uint8_t* codes, const Index3& dims, int i, int j, int k);

}  // namespace fivrs::sim
