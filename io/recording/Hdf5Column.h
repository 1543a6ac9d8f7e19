#pragma once
// One extendable dataset of a recording: 1-D (N) or 2-D (N, width), chunked and unlimited along
// N, created empty so that every file has every dataset. Rows are buffered in memory and
// appended in one H5Dset_extent + H5Dwrite per commit: a write per row would cost far more than
// the data itself at 1 kHz.
//
// Partly filled chunks: HDF5 compresses and stores a chunk each time rows are written into it,
// at a new place when its compressed size changed, and (in SWMR writing) does not reuse the
// space the old copy held. So a commit appends the rows that complete chunks and keeps the rest
// of the last chunk in memory through up to `holdCommits` commits (what a kill may lose grows by
// that many commit periods): chunks that fill quicker than that are stored once.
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
  // At a commit: how many buffered rows are due, those completing chunks, and all of them when
  // rows of the unfinished chunk were held through `holdCommits` commits already. Counts this
  // commit for the rows it holds.
  std::size_t rowsDue(int holdCommits);
  // Appends the first `rows` buffered rows to the file and drops them from the buffer.
  void write(std::size_t rows);
  void write() { write(pendingRows()); }
  // Closes the dataset (its cached chunks are written now); throws what HDF5 reports.
  void close() { dataset_.close(); }

  std::size_t pendingRows() const { return buffer_.size() / rowBytes_; }
  std::size_t pendingBytes() const { return buffer_.size(); }
  hsize_t rowsInFile() const { return rows_; }
  hid_t id() const { return dataset_.getId(); }

 private:
  H5::DataSet dataset_;
  H5::DataType type_;
  hsize_t width_;
  std::size_t rowBytes_;
  hsize_t chunkRows_;
  hsize_t heldChunk_ = 0;  // the chunk whose rows are held, and through how many commits
  int heldCommits_ = 0;
  hsize_t rows_ = 0;
  std::vector<unsigned char> buffer_;
};

}  // namespace fivrs::recording
