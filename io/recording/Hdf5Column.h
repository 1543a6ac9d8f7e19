#pragma once
// One extendable dataset of a recording: 1-D (N) or 2-D (N, width), chunked and unlimited along
// N, created empty so that every file has every dataset. Rows are buffered in memory and
// appended in one H5Dset_extent + H5Dwrite per commit: a write per row would cost far more than
// the data itself at 1 kHz.
#include <H5Cpp.h>

#include <string>
#include <vector>

#include "StorageLayout.h"

namespace fivrs::recording {

class Hdf5Column {
 public:
  // width 0: a 1-D dataset of `type`; otherwise (N, width).
  Hdf5Column(H5::Group& group, const std::string& name, const H5::DataType& type, hsize_t width,
             const ColumnLayout& layout);
  ~Hdf5Column();
  Hdf5Column(const Hdf5Column&) = delete;
  Hdf5Column& operator=(const Hdf5Column&) = delete;

  // Buffers one row: type size * max(width, 1) bytes.
  void add(const void* row);
  // Appends the buffered rows to the file and empties the buffer.
  void write();
  // Closes the dataset (its cached chunks are written now); throws what HDF5 reports.
  void close() { dataset_.close(); }

  std::size_t pendingRows() const { return buffer_.size() / rowBytes_; }
  std::size_t pendingBytes() const { return buffer_.size(); }
  hsize_t rowsInFile() const { return rows_; }

 private:
  H5::DataSet dataset_;
  H5::DataType type_;
  hsize_t width_;
  std::size_t rowBytes_;
  hsize_t rows_ = 0;
  std::vector<unsigned char> buffer_;
};

}  // namespace fivrs::recording
