#pragma once
// The recording cameras' group of a batch file (INTERFACES.md `/vision_data/continuous_data/`):
// l_img, r_img, segm (N, H, W, 3) uint8, depth (N, H, W) float32 mm, time (N). Created with the
// file when the session records cameras (SWMR allows no new datasets later), empty until frames
// come; a camera that is off keeps its dataset empty. One frame per chunk, written as it
// arrives: a frame is megabytes, so buffering several would outgrow the file's disk reserve.
// Compression by measurement (fivrs-bench record_cpu_share_10hz[_deflate], rendered-looking
// 640x480 frames, CPU per frame of four images): HDF5's deflate 1 + shuffle (zlib) 32 ms and
// 1.0 MB; libdeflate 1 22 ms, 0.95 MB; LZ4 6 ms, 1.25 MB; uncompressed 4 ms but 4.0 MB. So each
// frame is compressed here, as the datasets' pipeline would (ChunkCompressor.h), and stored with
// H5Dwrite_chunk; LZ4 by default (CameraCompression.h), deflate when files must open in any HDF5
// reader without a filter plugin (io/recording/README.md).
#include <H5Cpp.h>

#include <cstdint>
#include <memory>
#include <string>

#include "ChunkCompressor.h"
#include "core/CameraFrame.h"

namespace fivrs::recording {

class VisionWriter {
 public:
  // viaHdf5: declare the same pipeline but let HDF5's own filters compress (zlib level 1 for
  // deflate), the peer of the benchmark.
  VisionWriter(H5::H5File& file, int width, int height, CameraCompression compression = CameraCompression::Deflate,
               bool viaHdf5 = false);
  ~VisionWriter();
  VisionWriter(const VisionWriter&) = delete;
  VisionWriter& operator=(const VisionWriter&) = delete;

  // Appends one frame; a frame of another size is refused (false): the datasets' H and W are
  // fixed when the file is made.
  bool add(const CameraFrame& frame);
  std::uint64_t frames() const { return rows_; }
  // Bytes handed to HDF5 so far (uncompressed), for the recorder's reserve accounting.
  std::uint64_t bytesWritten() const { return bytes_; }
  void close();

 private:
  H5::DataSet create(H5::Group& g, const char* name, const H5::DataType& type, hsize_t channels);
  void append(H5::DataSet& d, const void* data, const H5::DataType& type, hsize_t channels, hsize_t rows);

  int width_, height_;
  std::unique_ptr<ChunkCompressor> compressor_;  // null: stored uncompressed
  bool viaHdf5_;
  H5::Group group_;
  H5::DataSet left_, right_, segm_, depth_, time_;
  hsize_t rows_ = 0, leftRows_ = 0, rightRows_ = 0, segmRows_ = 0, depthRows_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace fivrs::recording
