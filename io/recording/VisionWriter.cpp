#include "VisionWriter.h"

#include <algorithm>

#include "Hdf5Util.h"
#include "RecordingSchema.h"

namespace fivrs::recording {

VisionWriter::VisionWriter(H5::H5File& file, int width, int height, CameraCompression compression, bool viaHdf5)
    : width_(width), height_(height), compressor_(ChunkCompressor::make(compression)), viaHdf5_(viaHdf5) {
  group_ = ensureGroup(file, kVisionGroup);
  left_ = create(group_, column::kLeftImage, H5::PredType::NATIVE_UINT8, 3);
  right_ = create(group_, column::kRightImage, H5::PredType::NATIVE_UINT8, 3);
  segm_ = create(group_, column::kSegmentationImage, H5::PredType::NATIVE_UINT8, 3);
  depth_ = create(group_, column::kDepthImage, H5::PredType::NATIVE_FLOAT, 0);
  const hsize_t dims[1] = {0}, maxDims[1] = {H5S_UNLIMITED}, chunk[1] = {64};
  H5::DSetCreatPropList p;
  p.setChunk(1, chunk);
  time_ = group_.createDataSet(column::kVisionTime, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, dims, maxDims), p);
}

VisionWriter::~VisionWriter() = default;

H5::DataSet VisionWriter::create(H5::Group& g, const char* name, const H5::DataType& type, hsize_t channels) {
  const int rank = channels ? 4 : 3;
  const hsize_t h = hsize_t(height_), w = hsize_t(width_);
  const hsize_t dims[4] = {0, h, w, channels}, maxDims[4] = {H5S_UNLIMITED, h, w, channels};
  const hsize_t chunk[4] = {1, h, w, channels};
  H5::DSetCreatPropList p;
  p.setChunk(rank, chunk);
  if (compressor_) compressor_->declare(p);  // what the chunks decode with
  return g.createDataSet(name, type, H5::DataSpace(rank, dims, maxDims), p);
}

void VisionWriter::append(H5::DataSet& d, const void* data, const H5::DataType& type, hsize_t channels, hsize_t rows) {
  const int rank = channels ? 4 : 3;
  const hsize_t h = hsize_t(height_), w = hsize_t(width_);
  const hsize_t n[4] = {rows + 1, h, w, channels}, start[4] = {rows, 0, 0, 0}, count[4] = {1, h, w, channels};
  d.extend(n);
  const std::size_t bytes = type.getSize() * h * w * (channels ? channels : 1);
  bytes_ += bytes;
  if (compressor_ && !viaHdf5_) {  // one frame is one chunk
    const ChunkCompressor::Chunk c = compressor_->compress(data, bytes, type.getSize());
    if (H5Dwrite_chunk(d.getId(), H5P_DEFAULT, c.filterMask, start, c.bytes, c.data) < 0)
      throw H5::DataSetIException("VisionWriter", "H5Dwrite_chunk failed");
    return;
  }
  H5::DataSpace fs = d.getSpace();
  fs.selectHyperslab(H5S_SELECT_SET, count, start);
  d.write(data, type, H5::DataSpace(rank, count), fs);
}

bool VisionWriter::add(const CameraFrame& f) {
  if (f.width != width_ || f.height != height_) return false;
  const std::size_t rgb = std::size_t(width_) * height_ * 3;
  if (f.left.size() == rgb) append(left_, f.left.data(), H5::PredType::NATIVE_UINT8, 3, leftRows_++);
  if (f.right.size() == rgb) append(right_, f.right.data(), H5::PredType::NATIVE_UINT8, 3, rightRows_++);
  if (f.segmentation.size() == rgb) append(segm_, f.segmentation.data(), H5::PredType::NATIVE_UINT8, 3, segmRows_++);
  if (f.depthMm.size() == rgb / 3) append(depth_, f.depthMm.data(), H5::PredType::NATIVE_FLOAT, 0, depthRows_++);
  const hsize_t n[1] = {rows_ + 1}, start[1] = {rows_}, one[1] = {1};
  time_.extend(n);
  H5::DataSpace fs = time_.getSpace();
  fs.selectHyperslab(H5S_SELECT_SET, one, start);
  time_.write(&f.time, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, one), fs);
  ++rows_;
  bytes_ += sizeof(double);
  return true;
}

void VisionWriter::close() {
  for (H5::DataSet* d : {&left_, &right_, &segm_, &depth_, &time_}) d->close();
  group_.close();
}

}  // namespace fivrs::recording
