#include "NrrdDataReader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>

#include "NrrdCompression.h"
#include "NrrdPayloadIo.h"

namespace fivrs {

using nrrdio::File;
using nrrdio::fileLabel;
using nrrdio::kChunk;
using nrrdio::kGzipMaxRatio;
using nrrdio::skipLines;

NrrdDataReader::NrrdDataReader(const NrrdInfo& info, const std::string& headerPath, std::uint64_t attachedOffset)
    : info_(info), headerPath_(headerPath), attachedOffset_(attachedOffset) {}

bool NrrdDataReader::plan(std::string* why) {
  parts_.clear();
  const std::uint64_t elementSize = info_.elementSize();
  std::uint64_t perFile = elementSize, total = elementSize;
  for (int a = 0; a < info_.dimension; ++a) {
    if (total > std::numeric_limits<std::uint64_t>::max() / info_.sizes[a]) {
      *why = "header declares " + describeDeclaredArray(info_) + ", more than 2^64 bytes; the header is wrong";
      return false;
    }
    total *= info_.sizes[a];
    if (a < info_.dataFileSubdim) perFile *= info_.sizes[a];
  }
  totalBytes_ = total;
  const bool attached = info_.dataFiles.empty();
  if (attached) {
    parts_.push_back({headerPath_, attachedOffset_, total});
  } else {
    const std::uint64_t filesNeeded = total / perFile;
    if (filesNeeded != info_.dataFiles.size()) {
      *why = "'data file' names " + std::to_string(info_.dataFiles.size()) + " files but the sizes need " +
             std::to_string(filesNeeded) + " (one per " + std::to_string(info_.dataFileSubdim) +
             "-D block); fix the file list or the sizes";
      return false;
    }
    const std::filesystem::path dir = std::filesystem::path(headerPath_).parent_path();
    for (const std::string& name : info_.dataFiles) {
      const std::filesystem::path p(name);
      parts_.push_back({(p.is_absolute() ? p : dir / p).string(), 0, perFile});
    }
  }

  const std::string declared = "header declares " + describeDeclaredArray(info_) + " but ";
  const std::string verdict = ", the file is truncated or the header is wrong";
  for (const NrrdPayloadPart& part : parts_) {
    File file;
    if (!file.open(part.path, why)) return false;
    const std::uint64_t avail = file.size > part.offset ? file.size - part.offset : 0;
    const std::uint64_t skip = info_.byteSkip > 0 ? static_cast<std::uint64_t>(info_.byteSkip) : 0;
    const std::string where = attached ? "only " : fileLabel(part, false) + " holds only ";
    const std::string tail = attached ? " follow the header" : "";
    const std::string share = parts_.size() > 1 ? " (each file must provide " + formatByteCount(part.bytes) + ")" : "";
    switch (info_.encoding) {
      case NrrdEncoding::Raw:
        if (part.bytes > (avail > skip ? avail - skip : 0)) {
          *why = declared + where + std::to_string(avail) + " bytes of raw data" + tail + share + verdict;
          return false;
        }
        break;
      case NrrdEncoding::Gzip:
        // Saturating: a lying byte skip must not wrap the sum around and pass.
        if (avail > 0 && (part.bytes > UINT64_MAX - skip || part.bytes + skip > avail * kGzipMaxRatio + 4096)) {
          *why = declared + where + std::to_string(avail) + " bytes of gzip data" + tail +
                 ", which can expand to at most " + formatByteCount(avail * kGzipMaxRatio) + share + verdict;
          return false;
        }
        [[fallthrough]];
      case NrrdEncoding::Bzip2:
        if (avail == 0) {
          *why = declared + "no compressed data" + (attached ? std::string(" follows the header") : " is in " + fileLabel(part, false)) + verdict;
          return false;
        }
        break;
      case NrrdEncoding::Ascii:
        if (part.bytes / elementSize > (avail + 1) / 2) {
          *why = declared + where + std::to_string(avail) + " bytes of text" + tail + ", room for at most " +
                 std::to_string((avail + 1) / 2) + " numbers" + share + verdict;
          return false;
        }
        break;
      case NrrdEncoding::Hex:
        if (part.bytes > avail / 2) {
          *why = declared + where + std::to_string(avail) + " hex digits" + tail + share + verdict;
          return false;
        }
        break;
    }
    // A compressed or NIfTI file behind an uncompressed encoding would load as noise: refuse it.
    if (info_.encoding != NrrdEncoding::Gzip && info_.encoding != NrrdEncoding::Bzip2 && !attached && file.seek(0)) {
      unsigned char head[348] = {};
      const std::size_t n = std::fread(head, 1, sizeof head, file.f.get());
      const std::string label = fileLabel(part, false);
      if (n >= 2 && head[0] == 0x1f && head[1] == 0x8b) {
        *why = label + " is gzip-compressed but the header says 'encoding: " +
               std::string(info_.encoding == NrrdEncoding::Raw ? "raw" : "text") + "'; set 'encoding: gzip'";
        return false;
      }
      if (n >= 3 && std::memcmp(head, "BZh", 3) == 0) {
        *why = label + " is bzip2-compressed but the header does not say so; set 'encoding: bzip2'";
        return false;
      }
      if (n == sizeof head && info_.byteSkip == 0 && info_.lineSkip == 0 &&
          (std::memcmp(head + 344, "n+1", 4) == 0 || std::memcmp(head + 344, "ni1", 4) == 0)) {
        *why = label + " is a NIfTI-1 file: its header would be read as voxels; add 'byte skip: -1' "
               "(data at the end) or open the NIfTI file itself";
        return false;
      }
    }
  }
  return true;
}

bool NrrdDataReader::readInto(std::uint8_t* buffer, std::string* why) {
  Output out(buffer, totalBytes_, info_.elementSize(), false);
  return readAll(out, why);
}

bool NrrdDataReader::readInto(PayloadSink& sink, std::string* why) {
  const bool compressed = info_.encoding == NrrdEncoding::Gzip || info_.encoding == NrrdEncoding::Bzip2;
  if (compressed && info_.byteSkip == -1) {
    // Keeping "the last N bytes" of a stream needs the whole part in one place: decode into a
    // temporary buffer, then hand it on. Only 4-D segmentations with this rare layout get here.
    std::vector<std::uint8_t> temp(static_cast<std::size_t>(totalBytes_));
    if (!readInto(temp.data(), why)) return false;
    for (std::size_t at = 0; at < temp.size(); at += kChunk)
      if (!sink.write(temp.data() + at, std::min(kChunk, temp.size() - at))) {
        *why = sink.error();
        return false;
      }
    return true;
  }
  Output out(&sink, totalBytes_, info_.elementSize(), false);
  return readAll(out, why);
}

bool NrrdDataReader::readAll(Output& out, std::string* why) {
  // Text encodings produce native values; binary ones are swapped when the file is big endian.
  const bool text = info_.encoding == NrrdEncoding::Ascii || info_.encoding == NrrdEncoding::Hex;
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  const bool hostLittle = first == 1;
  out.setSwap(info_.encoding != NrrdEncoding::Ascii && info_.elementSize() > 1 && info_.bigEndian == hostLittle);
  for (const NrrdPayloadPart& part : parts_) {
    out.beginPart(part.bytes, info_.byteSkip == -1 && !text && info_.encoding != NrrdEncoding::Raw);
    bool ok = false;
    if (info_.encoding == NrrdEncoding::Raw) ok = readRawPart(part, out, why);
    else if (text) ok = readTextPart(part, out, why);
    else ok = readCompressedPart(part, out, why);
    if (!ok) {
      if (why->empty()) *why = out.sinkError();
      if (why->empty()) *why = "reading the data of " + nrrdio::fileLabel(part, info_.dataFiles.empty()) + " failed";
      return false;
    }
    out.endPart();
  }
  if (!out.finish()) {
    *why = out.sinkError();
    return false;
  }
  return true;
}

bool NrrdDataReader::readRawPart(const NrrdPayloadPart& part, Output& out, std::string* why) {
  File file;
  const bool attached = info_.dataFiles.empty();
  if (!file.open(part.path, why)) return false;
  file.seek(part.offset);
  if (info_.byteSkip == -1) {
    // The data is the last bytes of the file, whatever precedes it (line skip is moot).
    if (file.size < part.offset + part.bytes || !file.seek(file.size - part.bytes)) {
      *why = fileLabel(part, attached) + " is shorter than the " + std::to_string(part.bytes) +
             " bytes of data it must end with; the file is truncated or the header is wrong";
      return false;
    }
  } else {
    if (!skipLines(file, info_.lineSkip, why)) return false;
    if (!file.skipBytes(info_.byteSkip, why)) return false;
  }
  const std::uint64_t pos = file.tell();
  const std::uint64_t avail = file.size > pos ? file.size - pos : 0;
  if (avail < part.bytes) {
    *why = "header declares " + describeDeclaredArray(info_) + " but " + fileLabel(part, attached) + " holds only " +
           std::to_string(avail) + " bytes of raw data after the skips, the file is truncated or the header is wrong";
    return false;
  }
  while (out.done() < part.bytes) {
    std::size_t len = 0;
    std::uint8_t* w = out.window(&len);
    const std::size_t got = std::fread(w, 1, len, file.f.get());
    if (got == 0) {
      *why = "reading " + fileLabel(part, attached) + " failed after " + std::to_string(out.done()) +
             " bytes (" + std::strerror(errno) + ")";
      return false;
    }
    if (!out.commit(got)) return false;
  }
  return true;
}

bool NrrdDataReader::readCompressedPart(const NrrdPayloadPart& part, Output& out, std::string* why) {
  if (info_.encoding == NrrdEncoding::Gzip && info_.byteSkip == 0 && inflateWholePart(part, out)) return true;
  return streamCompressedPart(part, out, why);
}

bool NrrdDataReader::inflateWholePart(const NrrdPayloadPart& part, Output& out) {
  std::uint8_t* dst = out.wholePart();
  File file;
  std::string ignored;  // any problem here is found and explained by the streaming decoder
  if (!dst || part.bytes > std::numeric_limits<std::size_t>::max() || !file.open(part.path, &ignored) ||
      !file.seek(part.offset) || !skipLines(file, info_.lineSkip, &ignored))
    return false;
  const std::uint64_t pos = file.tell();
  const std::uint64_t avail = file.size > pos ? file.size - pos : 0;
  if (avail == 0 || avail > part.bytes / nrrdio::kWholeInflateMinRatio) return false;
  std::vector<std::uint8_t> in(static_cast<std::size_t>(avail));
  if (std::fread(in.data(), 1, in.size(), file.f.get()) != in.size()) return false;
  if (!inflateWhole(in.data(), in.size(), dst, static_cast<std::size_t>(part.bytes))) return false;
  return out.commit(static_cast<std::size_t>(part.bytes));
}

bool NrrdDataReader::streamCompressedPart(const NrrdPayloadPart& part, Output& out, std::string* why) {
  File file;
  if (!file.open(part.path, why) || !file.seek(part.offset) || !skipLines(file, info_.lineSkip, why)) {
    if (why->empty()) *why = "the data starts past the end of the file; the file is truncated";
    return false;
  }
  const bool attached = info_.dataFiles.empty();
  StreamInflater inflater(info_.encoding == NrrdEncoding::Gzip ? StreamInflater::Kind::Gzip
                                                               : StreamInflater::Kind::Bzip2);
  const std::string codec = inflater.name();
  const std::string label = fileLabel(part, attached);
  std::vector<std::uint8_t> in(kChunk), scratch(1u << 16);
  const std::uint8_t* inPtr = in.data();
  std::size_t inLen = 0;
  bool eof = false, first = true, ended = false;  // ended: the last member reached its end
  // Positive byte skips count decoded bytes for compressed encodings (teem's rule).
  std::uint64_t discard = info_.byteSkip > 0 ? static_cast<std::uint64_t>(info_.byteSkip) : 0;
  while (true) {
    if (inLen == 0 && !eof) {
      inLen = std::fread(in.data(), 1, in.size(), file.f.get());
      inPtr = in.data();
      eof = inLen < in.size();
      if (first && inLen > 0 && !inflater.looksLikeMemberStart(inPtr, inLen)) {
        *why = label + " does not hold " + codec + " data although the header says 'encoding: " + codec +
               "'; fix the encoding field";
        return false;
      }
      first = false;
    }
    std::uint8_t* outPtr = nullptr;
    std::size_t outLen = 0;
    const bool toScratch = discard > 0 || out.full();
    if (toScratch) {
      outPtr = scratch.data();
      outLen = discard > 0 ? static_cast<std::size_t>(std::min<std::uint64_t>(discard, scratch.size())) : scratch.size();
    } else {
      outPtr = out.window(&outLen);
    }
    std::uint8_t* const outStart = outPtr;
    const std::size_t inBefore = inLen;
    const StreamInflater::Status st = inflater.run(inPtr, inLen, outPtr, outLen);
    const auto produced = static_cast<std::size_t>(outPtr - outStart);
    if (toScratch && discard > 0) {
      discard -= produced;
    } else if (toScratch && produced > 0) {
      *why = "the " + codec + " data in " + label + " decodes to more than the " + std::to_string(part.bytes) +
             " bytes the header declares (" + describeDeclaredArray(info_) +
             "); fix sizes/type, or add 'byte skip' if the data follows another header (e.g. NIfTI: 'byte skip: -1')";
      return false;
    } else if (!toScratch && !out.commit(produced)) {
      return false;
    }
    if (st == StreamInflater::Status::Error) {
      *why = "the " + codec + " data in " + label + " is " + inflater.error() + "; the file is damaged, re-export it";
      return false;
    }
    if (st == StreamInflater::Status::End) {
      ended = true;
      if (inLen == 0 && !eof) {
        inLen = std::fread(in.data(), 1, in.size(), file.f.get());
        inPtr = in.data();
        eof = inLen < in.size();
      }
      // Another member (pigz, concatenated gzip) continues the data; other trailing bytes are
      // ignored, as teem does.
      if (inLen > 0 && inflater.looksLikeMemberStart(inPtr, inLen) && inflater.restart()) {
        ended = false;
        continue;
      }
      break;
    }
    if (produced == 0 && inBefore == inLen && (inLen > 0 || eof)) {
      if (inLen > 0) {
        *why = label + ": the " + codec + " stream stalls; the file is damaged, re-export it";
        return false;
      }
      break;  // input exhausted before the stream's end: truncated (reported below)
    }
  }
  const std::uint64_t got = std::min<std::uint64_t>(out.done(), part.bytes);
  if (discard > 0 || out.done() < part.bytes) {
    *why = "the " + codec + " data in " + label + " ends after " + std::to_string(discard > 0 ? 0 : got) +
           " of the " + std::to_string(part.bytes) + " bytes the header declares (" + describeDeclaredArray(info_) +
           "), the file is truncated or the header is wrong";
    return false;
  }
  // All voxels are there but the stream stops before its end: its checksum is missing, so
  // nothing says they are right.
  if (!ended) {
    *why = "the " + codec + " data in " + label + " stops before the end of its stream (its checksum is missing); "
           "the file is truncated, re-export it";
    return false;
  }
  return true;
}

std::string describeDeclaredArray(const NrrdInfo& info) {
  std::string s;
  // In double: the product of lying sizes may not fit 64 bits, and this is only for reading.
  double bytes = static_cast<double>(info.elementSize());
  for (std::size_t a = 0; a < info.sizes.size(); ++a) {
    s += (a ? "x" : "") + std::to_string(info.sizes[a]);
    bytes *= static_cast<double>(info.sizes[a]);
  }
  s += std::string(" ") + scalarTypeName(info.type);
  const bool overflow = bytes >= 1.8e19;
  return s + " (" + (overflow ? "over 18 EB" : formatByteCount(static_cast<std::uint64_t>(bytes))) + ")";
}

void swapBytes(std::uint8_t* data, std::size_t bytes, std::size_t elementSize) {
  if (elementSize < 2) return;
  for (std::size_t i = 0; i + elementSize <= bytes; i += elementSize) std::reverse(data + i, data + i + elementSize);
}

}  // namespace fivrs
