#pragma once
// Compresses one chunk of a dataset the way the dataset's filter pipeline would, for
// H5Dwrite_chunk: the recorder compresses camera frames itself (faster than HDF5's own filters)
// and readers decode them with the pipeline the dataset declares (declare()).
//   deflate: [shuffle, deflate], a zlib stream made by libdeflate (ChunkDeflater); every HDF5
//            reader decodes it.
//   lz4:     [shuffle, lz4] (HDF5 registered filter 32004); readers need that filter: Debian's
//            hdf5-filter-plugin (found by HDF5 without configuration), `pip install hdf5plugin`
//            + `import hdf5plugin` for other h5py builds, HDF5_PLUGIN_PATH for MATLAB.
// Measured on the recording cameras' 640x480 frames: VisionWriter.h, io/recording/README.md.
#include <H5Cpp.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "CameraCompression.h"

namespace fivrs::recording {

class ChunkCompressor {
 public:
  virtual ~ChunkCompressor() = default;

  struct Chunk {
    const void* data;
    std::size_t bytes;
    // H5Dwrite_chunk's filter mask for the declared pipeline: 0 when every filter was applied;
    // all bits set when the data did not get smaller and is stored as it is (the filters are
    // declared optional, so readers then skip them).
    std::uint32_t filterMask;
  };
  // The chunk to store for `bytes` of data of `elementSize`-byte elements; valid until the next
  // call.
  virtual Chunk compress(const void* data, std::size_t bytes, std::size_t elementSize) = 0;
  // Adds the pipeline this compressor's chunks decode with to a dataset's creation list.
  virtual void declare(H5::DSetCreatPropList& create) const = 0;

  // The compressor for `c` (null for None).
  static std::unique_ptr<ChunkCompressor> make(CameraCompression c);

 protected:
  // HDF5's shuffle filter: byte b of every element, for b = 0..size-1; a tail shorter than an
  // element stays as it is; one-byte elements are left alone (the filter does the same).
  // Returns `data` itself or the shuffled copy.
  const unsigned char* shuffle(const void* data, std::size_t bytes, std::size_t elementSize);

 private:
  std::vector<unsigned char> shuffled_;
};

}  // namespace fivrs::recording
