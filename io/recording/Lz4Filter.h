#pragma once
// HDF5's registered LZ4 filter (32004), built in: the recorder's camera frames are stored with
// it (ChunkLz4), and the workstation reads them back (replay, gaze-to-segment mapping) without
// depending on an installed filter plugin. Same chunk format as the plugin (HDF5Group's
// hdf5_plugins H5Zlz4.c, Debian hdf5-filter-plugin), so either decodes what the other wrote.
namespace fivrs::recording {

// Registers the filter with HDF5 in this process, once; later calls do nothing. Returns false
// when HDF5 refused it (then the plugin, if installed, is what HDF5 finds).
bool registerLz4Filter();

}  // namespace fivrs::recording
