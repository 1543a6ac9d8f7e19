#include "NrrdReader.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <new>
#include <system_error>
#include <thread>

#include "NrrdDataReader.h"
#include "NrrdHeader.h"
#include "NrrdLayout.h"
#include "SegNrrdStorage.h"

namespace fivrs {

namespace {

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23  // Linux 5.14; older kernels answer EINVAL and nothing happens
#endif

// Volumes are allocated without being written (ZeroedAllocator), so the decoder's first write to
// each page costs a page fault in which the kernel maps and zeroes it: for a 512^3 volume about
// half as long again as inflating it. This maps the pages from a second thread while the decoder
// fills the buffer; MADV_POPULATE_WRITE does not change what the pages hold, so it is safe while
// the decoder writes. Big buffers only, and only with a second core; the destructor joins.
class ConcurrentPrefault {
 public:
  ConcurrentPrefault(std::uint8_t* data, std::size_t size) {
    if (size < (32u << 20) || std::thread::hardware_concurrency() < 2) return;
    const long pageSize = ::sysconf(_SC_PAGESIZE);
    if (pageSize <= 0) return;
    const auto page = static_cast<std::uintptr_t>(pageSize);
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + size) / page * page;
    if (end <= begin) return;
    // Transparent huge pages where the system offers them on request (Debian's default,
    // "madvise"): one fault maps 2 MB instead of 4 KB, and the mapping keeps ahead of libdeflate,
    // which fills the buffer faster than 4 KB faults can map it. Advice only: ignored elsewhere.
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    try {
      thread_ = std::thread([begin, end] { ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE); });
    } catch (const std::system_error&) {
      // no thread: the decoder's own page faults map the pages
    }
  }
  ~ConcurrentPrefault() {
    if (thread_.joinable()) thread_.join();
  }
  ConcurrentPrefault(const ConcurrentPrefault&) = delete;
  ConcurrentPrefault& operator=(const ConcurrentPrefault&) = delete;

 private:
  std::thread thread_;
};

// Decodes the whole array into `v`, mapping its pages concurrently (see above).
bool readIntoVolume(NrrdDataReader& data, Volume& v, std::string* why) {
  ConcurrentPrefault prefault(v.bytes().data(), v.bytes().size());
  return data.readInto(v.bytes().data(), why);
}

// "CT.seg.nrrd" -> "CT": the name users see.
std::string stemOf(const std::string& fileName) {
  std::string lower = fileName;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* ext : {".seg.nrrd", ".seg.nhdr", ".nrrd", ".nhdr"}) {
    const std::string e(ext);
    if (lower.size() > e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0)
      return fileName.substr(0, fileName.size() - e.size());
  }
  return std::filesystem::path(fileName).stem().string();
}

bool readSegmentation(const NrrdHeaderText& text, const NrrdInfo& info, const NrrdLayout& layout,
                      NrrdDataReader& data, Dataset& ds, std::string* why) {
  SegNrrdTable table = readSegNrrdTable(text);
  const int layers = static_cast<int>(layout.listSize);
  if (layout.listSize > 255) {
    *why = "it has " + std::to_string(layout.listSize) + " label layers along axis " + std::to_string(layout.listAxis) +
           "; a segmentation with that many overlapping layers is not supported";
    return false;
  }
  std::shared_ptr<Segmentation> seg;
  if (layout.listAxis < 0 && info.type == ScalarType::UInt8 && !table.legacy) {
    // The usual Slicer file: decode straight into the layer, which is also the image: one
    // buffer, so an edit of the labels is an edit of the image (the image of a seg file IS its
    // labels).
    auto labels = std::make_shared<Volume>(layout.geometry, ScalarType::UInt8);
    if (!readIntoVolume(data, *labels, why)) return false;
    seg = std::make_shared<Segmentation>(layout.geometry, 0);
    seg->addLayer(labels);
    ds.image = labels;
  } else if (layout.listAxis < 0) {
    // One layer of another type (or legacy values to binarize): decode into the image (the
    // file's type), then take its labels.
    seg = std::make_shared<Segmentation>(layout.geometry, 1);
    ds.image = std::make_shared<Volume>(layout.geometry, info.type);
    if (!readIntoVolume(data, *ds.image, why)) return false;
    if (!labelsToLayer(*ds.image, seg->layer(0), table.legacy, why)) return false;
  } else {
    // Several layers: scatter the interleaved elements into the layers as they are decoded;
    // the image is layer 0.
    seg = std::make_shared<Segmentation>(layout.geometry, layers);
    auto sink = makeLayerScatterSink(*seg, layout, info.type, table.legacy);
    if (!data.readInto(*sink, why)) return false;
    ds.image = seg->layerPtr(0);
  }
  finishSegmentTable(*seg, table);
  ds.modality = "SEG";
  ds.segmentation = seg;
  ds.warnings.insert(ds.warnings.end(), table.warnings.begin(), table.warnings.end());
  attachSegNrrdMetadata(seg, std::move(table.metadata));
  return true;
}

}  // namespace

LoadResult readNrrd(const std::string& path) {
  LoadResult r;
  r.path = path;
  r.format = "nrrd";
  std::string why;
  auto fail = [&](const std::string& reason) {
    r.datasets.clear();
    r.error = path + ": " + reason;
    return r;
  };
  NrrdHeaderText text;
  NrrdInfo info;
  NrrdLayout layout;
  if (!readNrrdHeaderText(path, &text, &why) || !interpretNrrdHeader(text, &info, &why) ||
      !computeNrrdLayout(info, &layout, &why))
    return fail(why);
  const bool seg = isSegNrrdHeader(text);
  if (seg) r.format = "seg.nrrd";
  if (!seg && layout.listAxis >= 0) {
    const std::string kind = info.kinds.empty() ? "" : " (kind " + info.kinds[layout.listAxis] + ")";
    return fail("axis " + std::to_string(layout.listAxis) + kind + " holds " + std::to_string(layout.listSize) +
                " components per voxel (vectors, colours or a time series); only scalar volumes and 3D Slicer "
                "segmentations load. Extract one component (e.g. 'unu slice' or 3D Slicer) and open that");
  }
  NrrdDataReader data(info, path, text.headerBytes);
  if (!data.plan(&why)) return fail(why);

  // Refuse what cannot fit in memory before allocating: the image, plus the label layers (a
  // uint8 3-D file's or a layered file's image is its layer 0, no extra memory).
  const std::uint64_t voxels = layout.geometry.voxelCount();
  std::uint64_t needed = data.totalBytes();
  if (seg) needed = layout.listAxis >= 0 ? voxels * layout.listSize
                    : info.type == ScalarType::UInt8 && !text.keyValue("Segmentation_Extent") ? data.totalBytes()
                                                                                : data.totalBytes() + voxels;
  const std::uint64_t available = availableMemoryBytes().value_or(0);
  if (available > 0 && needed > available)
    return fail("header declares " + describeDeclaredArray(info) + "; loading it needs " + formatByteCount(needed) +
                " of memory but only " + formatByteCount(available) +
                " is available; close other programs, or crop or downsample the volume first");

  auto ds = std::make_shared<Dataset>();
  const std::string fileName = std::filesystem::path(path).filename().string();
  ds->id = fileName;
  ds->name = stemOf(fileName);
  ds->description = info.content;
  ds->sourcePath = path;
  ds->format = r.format;
  ds->warnings = layout.warnings;
  try {
    if (seg) {
      if (!readSegmentation(text, info, layout, data, *ds, &why)) return fail(why);
    } else {
      // NRRD has no modality field; "OT" (DICOM's "other") unless a custom field names one.
      const std::string* modality = text.keyValue("modality");
      ds->modality = modality && !modality->empty() ? *modality : "OT";
      ds->image = std::make_shared<Volume>(layout.geometry, info.type);
      if (!readIntoVolume(data, *ds->image, &why)) return fail(why);
    }
  } catch (const std::bad_alloc&) {
    return fail("out of memory allocating " + formatByteCount(needed) + " for " + describeDeclaredArray(info) +
                "; close other programs, or crop or downsample the volume first");
  }
  r.datasets.push_back(ds);
  return r;
}

}  // namespace fivrs
