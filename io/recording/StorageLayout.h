#pragma once
// How the recording's datasets are chunked and compressed. The defaults were chosen by measuring
// (tests/io/recording/recording_probe.cpp `compression`; figures in README.md of this folder):
// with a flush every 0.5 s, HDF5 rewrites each partly filled compressed chunk at every flush and
// rarely reuses the space the old copy held, so chunks much larger than what arrives between two
// flushes make files *larger*, not smaller. Deflate with byte shuffle halves the data; deflate's
// level hardly matters (1..9 within 2 %), at under 1 % of a core.
#include <cstddef>

namespace fivrs::recording {

struct ColumnLayout {
  std::size_t chunkRows = 1024;
  int gzipLevel = 0;     // 0: no compression
  bool shuffle = false;  // byte shuffle before deflate (helps doubles and small integers)
};

struct StorageLayout {
  // Rows of a chunk that is not full wait in memory through up to this many commits
  // (Hdf5Column.h): with the recorder's commit every 0.2 s, a kill loses at most 0.8 s.
  int partialChunkHoldCommits = 3;
  // drill_pose, burr_pose, drill_force_feedback: ~1000 rows/s, ~500 per flush.
  ColumnLayout continuous{512, 4, true};
  // voxels_removed, voxels_restored: bursts of tens of thousands per second.
  ColumnLayout voxels{2048, 4, true};
  // voxel_time_stamp, voxels_restored/time_stamp: the removals of one tick share its time, and
  // deflate finds those repeated 8-byte values better unshuffled (59 vs 129 kB for the 142 000
  // removals of a 20 s stroke; poses and wrenches are the other way round).
  ColumnLayout voxelTimes{2048, 4, false};
  // events and burr changes: a few per minute.
  ColumnLayout sparse{64, 4, true};
};

}  // namespace fivrs::recording
