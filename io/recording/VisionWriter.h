#pragma once
// The recording cameras' group of a batch file (INTERFACES.md `/vision_data/continuous_data/`):
// l_img, r_img, segm (N, H, W, 3) uint8, depth (N, H, W) float32 mm, time (N). Created with the
// file when the session records cameras (SWMR allows no new datasets later), empty until frames
// come; a camera that is off keeps its dataset empty. One frame per chunk, written as it
// arrives: a frame is megabytes, so buffering several would outgrow the file's disk reserve.
// Compression by measurement (fivrs-bench record_cpu_share, rendered-looking 640x480 frames, CPU
// per frame of four images): HDF5's deflate 1 + shuffle (zlib) 33 ms and 1.0 MB; deflate 4 +
// shuffle 44 ms, 0.9 MB; uncompressed 1.7 ms but 4.0 MB. So each frame is compressed here, as
// the datasets' shuffle + deflate pipeline would, with libdeflate (ChunkDeflater.h) and stored
// with H5Dwrite_chunk: about half zlib's CPU, readable by any HDF5 reader.
#include <H5Cpp.h>

#include <cstdint>
#include <memory>
#include <string>

#include "ChunkDeflater.h"
#include "core/CameraFrame.h"

namespace fivrs::recording {

class VisionWriter {
 public:
  // gzipLevel: libdeflate's level (1 fastest); 0 stores the frames uncompressed. viaHdf5: let
  // HDF5's own filters (zlib) compress instead, the peer of the benchmark.
  VisionWriter(H5::H5File& file, int width, int height, int gzipLevel = 1, bool viaHdf5 = false);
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

  int width_, height_, gzip_;
  std::unique_ptr<ChunkDeflater> deflater_;
  H5::Group group_;
  H5::DataSet left_, right_, segm_, depth_, time_;
  hsize_t rows_ = 0, leftRows_ = 0, rightRows_ = 0, segmRows_ = 0, depthRows_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace fivrs::recording
