#include "Hdf5Column.h"

#include <algorithm>

namespace fivrs::recording {

Hdf5Column::Hdf5Column(H5::Group& group, const std::string& name, const H5::DataType& type, hsize_t width,
                       const ColumnLayout& layout)
    : type_(type),
      width_(width),
      rowBytes_(type.getSize() * std::max<hsize_t>(width, 1)),
      chunkRows_(std::max<hsize_t>(layout.chunkRows, 1)) {
  const int rank = width == 0 ? 1 : 2;
  const hsize_t dims[2] = {0, width};
  const hsize_t maxDims[2] = {H5S_UNLIMITED, width};
  const hsize_t chunk[2] = {chunkRows_, width};
  H5::DSetCreatPropList create;
  create.setChunk(rank, chunk);
  if (layout.shuffle && layout.gzipLevel > 0) create.setShuffle();
  if (layout.gzipLevel > 0) create.setDeflate(layout.gzipLevel);
  // Fresh chunks start as zeros (the default fill value), never as uninitialised memory: a
  // partly filled chunk is flushed as it is, and stale process memory must not reach the file.
  create.setFillTime(H5D_FILL_TIME_ALLOC);
  dataset_ = group.createDataSet(name, type, H5::DataSpace(rank, dims, maxDims), create);
}

Hdf5Column::~Hdf5Column() {
  // The C++ API's own destructor prints a failed close to stderr; close here instead, quietly.
  // A failed H5Dclose still releases the id, so the member's destructor does nothing more.
  try {
    dataset_.close();
  } catch (const H5::Exception&) {
  }
}

void Hdf5Column::add(const void* row) {
  const auto* bytes = static_cast<const unsigned char*>(row);
  buffer_.insert(buffer_.end(), bytes, bytes + rowBytes_);
}

std::size_t Hdf5Column::rowsDue(int holdCommits) {
  const hsize_t pending = pendingRows();
  const hsize_t end = rows_ + pending;
  if (end % chunkRows_ == 0) return pending;  // nothing unfinished (or nothing at all)
  const hsize_t unfinished = end / chunkRows_;
  if (unfinished != heldChunk_ || heldCommits_ == 0) {
    heldChunk_ = unfinished;
    heldCommits_ = 0;
  }
  if (++heldCommits_ > holdCommits) {
    heldCommits_ = 0;
    return pending;
  }
  const hsize_t fullEnd = unfinished * chunkRows_;
  return fullEnd > rows_ ? fullEnd - rows_ : 0;
}

void Hdf5Column::write(std::size_t rows) {
  const hsize_t n = std::min<hsize_t>(rows, pendingRows());
  if (n == 0) return;
  const int rank = width_ == 0 ? 1 : 2;
  const hsize_t newDims[2] = {rows_ + n, width_};
  dataset_.extend(newDims);
  H5::DataSpace fileSpace = dataset_.getSpace();
  const hsize_t start[2] = {rows_, 0};
  const hsize_t count[2] = {n, width_};
  fileSpace.selectHyperslab(H5S_SELECT_SET, count, start);
  H5::DataSpace memorySpace(rank, count);
  dataset_.write(buffer_.data(), type_, memorySpace, fileSpace);
  rows_ += n;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(n * rowBytes_));
}

}  // namespace fivrs::recording
