#pragma once
#include "io/common/MemoryGuard.h"
// The voxel payload of a NRRD file: where it is (after the header, or in detached files, with
// line/byte skips), checks that the files can hold what the header declares before anything is
// allocated, and the decoders (raw, gzip, bzip2, ascii, hex) that stream it into its final
// buffer, byte-swapped to native order.
#include <cstdint>
#include <string>
#include <vector>

#include "NrrdHeader.h"

namespace fivrs {

// Receives decoded bytes in file order, native byte order, whole elements, when they cannot go
// straight into one buffer (the layers of a 4-D segmentation are scattered on arrival).
class PayloadSink {
 public:
  virtual ~PayloadSink() = default;
  // Returns false to stop decoding; error() then says why.
  virtual bool write(const std::uint8_t* data, std::size_t size) = 0;
  virtual std::string error() const { return {}; }
};

struct NrrdPayloadPart {
  std::string path;          // the file holding this part (the header itself when attached)
  std::uint64_t offset = 0;  // where its encoded data starts, before line/byte skips
  std::uint64_t bytes = 0;   // decoded bytes it provides
};

class NrrdDataReader {
 public:
  // `headerPath`: the .nrrd/.nhdr; detached names are relative to its folder.
  // `attachedOffset`: where data starts when it follows the header (NrrdHeaderText::headerBytes).
  NrrdDataReader(const NrrdInfo& info, const std::string& headerPath, std::uint64_t attachedOffset);

  // Splits the array over the data files and checks, from file sizes alone, that every file
  // can hold its share (raw bytes, gzip's 1032:1 limit, two characters per text value), so a
  // lying header is refused before any allocation. `why` has no path prefix.
  bool plan(std::string* why);

  const std::vector<NrrdPayloadPart>& parts() const { return parts_; }
  std::uint64_t totalBytes() const { return totalBytes_; }

  // Decodes everything into `buffer` (totalBytes() long). Errors (without path prefix) say what
  // is wrong: truncated data, data longer than declared, corrupt streams, bad numbers.
  bool readInto(std::uint8_t* buffer, std::string* why);
  bool readInto(PayloadSink& sink, std::string* why);

 private:
  class Output;
  bool readAll(Output& out, std::string* why);
  bool readRawPart(const NrrdPayloadPart& part, Output& out, std::string* why);
  bool readCompressedPart(const NrrdPayloadPart& part, Output& out, std::string* why);
  // gzip through libdeflate in one call where the part allows it (see NrrdPayloadIo.h); false
  // (nothing committed) sends the part to the streaming decoder, which also reports errors.
  bool inflateWholePart(const NrrdPayloadPart& part, Output& out);
  bool streamCompressedPart(const NrrdPayloadPart& part, Output& out, std::string* why);
  bool readTextPart(const NrrdPayloadPart& part, Output& out, std::string* why);

  NrrdInfo info_;
  std::string headerPath_;
  std::uint64_t attachedOffset_ = 0;
  std::vector<NrrdPayloadPart> parts_;
  std::uint64_t totalBytes_ = 0;
};

// "99999x99999x99999 int16 (1.9 PB)": what the header declares, for error messages.
std::string describeDeclaredArray(const NrrdInfo& info);
// In-place byte swap of `bytes` bytes of elements of `elementSize`.
void swapBytes(std::uint8_t* data, std::size_t bytes, std::size_t elementSize);

}  // namespace fivrs
