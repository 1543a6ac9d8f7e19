#include "NrrdWriter.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "NrrdCompression.h"
#include "NrrdHeader.h"
#include "NrrdLayout.h"

namespace fivrs {

namespace {

// zlib level 1: label maps and CT compress nearly as well as at the default level, several
// times faster, which matters for 512^3 saves during a session.
constexpr int kGzipLevel = 1;

bool hostIsLittleEndian() {
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// The header teem writes, field for field (3D Slicer's files start the same way).
std::string headerText(ScalarType type, const ImageGeometry& g, int layers,
                       const std::map<std::string, std::string>& keyValues) {
  const auto dirs = spaceDirectionsOf(g);
  std::string h = "NRRD0004\n# Complete NRRD file format specification at:\n"
                  "# http://teem.sourceforge.net/nrrd/format.html\n";
  h += std::string("type: ") + nrrdTypeName(type) + "\n";
  h += "dimension: " + std::to_string(layers > 1 ? 4 : 3) + "\n";
  h += "space: left-posterior-superior\n";
  h += "sizes: " + (layers > 1 ? std::to_string(layers) + " " : std::string()) + std::to_string(g.dims[0]) + " " +
       std::to_string(g.dims[1]) + " " + std::to_string(g.dims[2]) + "\n";
  h += std::string("space directions: ") + (layers > 1 ? "none " : "") + nrrdFormatVector(dirs[0].data(), 3) + " " +
       nrrdFormatVector(dirs[1].data(), 3) + " " + nrrdFormatVector(dirs[2].data(), 3) + "\n";
  h += std::string("kinds: ") + (layers > 1 ? "list " : "") + "domain domain domain\n";
  if (scalarSize(type) > 1) h += std::string("endian: ") + (hostIsLittleEndian() ? "little" : "big") + "\n";
  h += "encoding: gzip\n";
  h += "space origin: " + nrrdFormatVector(g.origin.data(), 3) + "\n";
  for (const auto& [key, value] : keyValues) h += key + ":=" + nrrdEscape(value) + "\n";
  return h + "\n";
}

// Header, then the gzip payload from `produce`, into "<path>.partial", renamed on success.
bool writeFile(const std::string& path, const std::string& header,
               const std::function<bool(GzipFileWriter&)>& produce, std::string* error) {
  const std::string temp = path + ".partial" + std::to_string(::getpid());
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(temp.c_str(), "wb"), &std::fclose);
  if (!f) {
    *error = "cannot create '" + path + "' (" + std::strerror(errno) + "); check that the folder exists and is writable";
    return false;
  }
  bool ok = std::fwrite(header.data(), 1, header.size(), f.get()) == header.size();
  std::string why = ok ? "" : std::string(std::strerror(errno));
  if (ok) {
    GzipFileWriter gz(f.get(), kGzipLevel);
    ok = produce(gz) && gz.finish();
    if (!ok) why = gz.error();
  }
  if (ok && std::fflush(f.get()) != 0) {
    ok = false;
    why = std::strerror(errno);
  }
  const int closed = std::fclose(f.release());
  std::error_code ec;
  if (ok && closed == 0) std::filesystem::rename(temp, path, ec);
  if (!ok || closed != 0 || ec) {
    std::filesystem::remove(temp, ec);
    *error = "cannot write '" + path + "' (" + (why.empty() ? std::string("rename failed") : why) +
             "); check free disk space and permissions";
    return false;
  }
  return true;
}

bool checkVolume(const Volume& v, const std::string& path, std::string* error) {
  const ImageGeometry& g = v.geometry();
  if (g.dims[0] < 1 || g.dims[1] < 1 || g.dims[2] < 1 || v.bytes().size() != v.voxelCount() * scalarSize(v.scalarType())) {
    *error = "cannot write '" + path + "': the volume is empty or its voxel buffer does not match its " +
             std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) + "x" + std::to_string(g.dims[2]) + " grid";
    return false;
  }
  return true;
}

}  // namespace

bool writeNrrd(const Volume& volume, const std::string& path, std::string* error) {
  if (!checkVolume(volume, path, error)) return false;
  const std::string header = headerText(volume.scalarType(), volume.geometry(), 1, {});
  return writeFile(path, header, [&](GzipFileWriter& gz) {
    return gz.write(volume.bytes().data(), volume.bytes().size());
  }, error);
}

bool writeSegNrrd(const Segmentation& segmentation, const SegNrrdMetadata& metadata, const std::string& path,
                  std::string* error) {
  const int layers = segmentation.layerCount();
  if (layers < 1) {
    *error = "cannot write '" + path + "': the segmentation has no label layer";
    return false;
  }
  for (int l = 0; l < layers; ++l)
    if (!checkVolume(segmentation.layer(l), path, error)) return false;
  for (const Segment& s : segmentation.segments())
    if (s.layer < 0 || s.layer >= layers || s.labelValue < 1 || s.labelValue > 255) {
      *error = "cannot write '" + path + "': segment '" + s.name + "' is label " + std::to_string(s.labelValue) +
               " on layer " + std::to_string(s.layer) + ", but labels are 1..255 on layers 0.." +
               std::to_string(layers - 1) + "; fix the segment table";
      return false;
    }
  const std::string header =
      headerText(ScalarType::UInt8, segmentation.geometry(), layers, segNrrdFields(segmentation, metadata));
  return writeFile(path, header, [&](GzipFileWriter& gz) {
    if (layers == 1) return gz.write(segmentation.layer(0).bytes().data(), segmentation.layer(0).bytes().size());
    // Interleave the layers (layer axis fastest, as Slicer writes) one chunk at a time.
    const std::size_t voxels = segmentation.geometry().voxelCount();
    const std::size_t perChunk = (1u << 20) / static_cast<std::size_t>(layers);
    std::vector<std::uint8_t> chunk(perChunk * static_cast<std::size_t>(layers));
    std::vector<const std::uint8_t*> src;
    for (int l = 0; l < layers; ++l) src.push_back(segmentation.layer(l).data<std::uint8_t>());
    for (std::size_t v0 = 0; v0 < voxels; v0 += perChunk) {
      const std::size_t n = std::min(perChunk, voxels - v0);
      std::uint8_t* out = chunk.data();
      for (std::size_t v = v0; v < v0 + n; ++v)
        for (int l = 0; l < layers; ++l) *out++ = src[l][v];
      if (!gz.write(chunk.data(), n * static_cast<std::size_t>(layers))) return false;
    }
    return true;
  }, error);
}

bool writeSegNrrd(const Dataset& dataset, const std::string& path, std::string* error) {
  if (dataset.segmentation && dataset.segmentation->layerCount() > 0)
    return writeSegNrrd(*dataset.segmentation, segNrrdMetadataOf(dataset.segmentation.get()), path, error);
  if (!dataset.image) {
    *error = "cannot write '" + path + "': the dataset has no image";
    return false;
  }
  // No segmentation: a labelmap image becomes one, as Slicer imports a labelmap volume.
  Segmentation labels(dataset.image->geometry(), 1);
  std::string why;
  if (!labelsToLayer(*dataset.image, labels.layer(0), false, &why)) {
    *error = "cannot write '" + path + "' as a segmentation: '" + dataset.name + "' has no segments and its " + why +
             "; save it as .nrrd instead";
    return false;
  }
  SegNrrdTable table;
  finishSegmentTable(labels, table);
  return writeSegNrrd(labels, SegNrrdMetadata{}, path, error);
}

}  // namespace fivrs
