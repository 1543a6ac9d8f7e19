#pragma once
// How the recording's datasets are chunked and compressed. The defaults were chosen by measuring
// (tests/io/recording/recording_probe.cpp `compression`, fivrs-bench record_size_ratio_vs_gzip6;
// figures in README.md of this folder): a chunk written partly filled is written again, to a new
// place, when more rows come, and SWMR writing never reuses the old place; so rows wait for their
// chunk to fill (up to partialChunkHoldCommits) and chunks are sized to fill within that wait at
// the data's rate. Larger chunks compress better (512 rows: 2.4x smaller time stamps than 128).
// Deflate with byte shuffle halves the data; the level hardly matters, at under 2 % of a core.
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
