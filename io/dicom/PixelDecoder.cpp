#include "PixelDecoder.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <set>
#include <sstream>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfcache.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>

#include "DicomLibraries.h"
#include "Jpeg2000Decoder.h"
#include "Parallel.h"
#include "PixelConvert.h"
#include "io/common/MemoryGuard.h"

namespace fivrs::dicom {

namespace {

enum class Status { Missing, Ok, Truncated, Failed };

std::string baseName(const std::string& p) { return std::filesystem::path(p).filename().string(); }

std::string number(double v) {
  std::ostringstream s;
  s.precision(7);
  s << v;
  return s.str();
}

bool isJpeg2000(const DicomFile& f) {
  return f.transferSyntaxUid.rfind("1.2.840.10008.1.2.4.9", 0) == 0;  // .90 .. .93
}

// Reads the stored bytes of a file's frames: native by partial reads from the file, encapsulated
// through DCMTK's codecs or (JPEG 2000) OpenJPEG. One instance per file and thread.
class FrameSource {
 public:
  explicit FrameSource(const DicomFile& f) : file_(f) {}

  bool open(std::string* why) {
    // The scan's parsed header when it kept one, else parse the file again.
    OFCondition c = EC_Normal;
    if (file_.dataset) {
      ff_ = file_.dataset;
    } else {
      ff_ = std::make_shared<DcmFileFormat>();
      c = ff_->loadFile(file_.path.c_str(), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect);
    }
    DcmDataset& ds = *ff_->getDataset();
    if (ds.findAndGetElement(DCM_PixelData, pixels_).bad() || !pixels_) {
      *why = std::string("cannot read its pixel data (") + c.text() + ")";
      return false;
    }
    // DCMTK's codecs find a frame's fragments from NumberOfFrames: give them the count the
    // scanner bounded by the fragments present (DicomFile::numberOfFrames), not the claim.
    if (file_.encapsulated && !file_.framesProblem.empty())
      ds.putAndInsertString(DCM_NumberOfFrames, std::to_string(file_.numberOfFrames).c_str());
    return isJpeg2000(file_) ? openJpeg2000(why) : true;
  }

  SampleLayout layout() const { return layout_; }
  std::size_t frameBytes() const { return frameBytes_; }

  // Writes frame `index` into buf (frameBytes() long) and returns the bytes that came from the
  // file: less than frameBytes() when the pixel data ends early, 0 with *why when it failed.
  std::size_t read(int index, uint8_t* buf, std::string* why) {
    if (jpeg2000_) return readJpeg2000(index, buf, why);
    if (file_.encapsulated) return readEncapsulated(index, buf, why);
    return readNative(index, buf);
  }

 private:
  std::size_t readNative(int index, uint8_t* buf) {
    const unsigned long long off = static_cast<unsigned long long>(index) * frameBytes_;
    const unsigned long long declared = pixels_->getLength();
    if (off >= declared) return 0;
    std::size_t want = static_cast<std::size_t>(std::min<unsigned long long>(frameBytes_, declared - off));
    if (pixels_->getPartialValue(buf, static_cast<Uint32>(off), static_cast<Uint32>(want), &cache_).good())
      return want;
    // The file ends inside the value: keep what is there, row by row.
    const std::size_t rowBytes = frameBytes_ / static_cast<std::size_t>(std::max(1, file_.rows));
    std::size_t got = 0;
    while (got + rowBytes <= want &&
           pixels_->getPartialValue(buf + got, static_cast<Uint32>(off + got),
                                    static_cast<Uint32>(rowBytes), &cache_).good())
      got += rowBytes;
    return got;
  }

  std::size_t readEncapsulated(int index, uint8_t* buf, std::string* why) {
    DcmPixelData* px = dynamic_cast<DcmPixelData*>(pixels_);
    if (!px) {
      *why = "its encapsulated pixel data is malformed";
      return 0;
    }
    // DCMTK finds a frame's first fragment itself when frames are read in order.
    Uint32 start = index == lastFrame_ + 1 ? nextFragment_ : 0;
    const Uint32 bufSize = static_cast<Uint32>(frameBytes_ + (frameBytes_ & 1));
    if (scratch_.size() < bufSize) scratch_.resize(bufSize);
    OFString colorModel;
    const OFCondition c = px->getUncompressedFrame(ff_->getDataset(), static_cast<Uint32>(index), start,
                                                   scratch_.data(), bufSize, colorModel, &cache_);
    if (c.bad()) {
      *why = std::string("the codec failed on frame ") + std::to_string(index + 1) + " (" + c.text() + ")";
      lastFrame_ = -2;
      return 0;
    }
    nextFragment_ = start;
    lastFrame_ = index;
    std::memcpy(buf, scratch_.data(), frameBytes_);
    return frameBytes_;
  }

  // JPEG 2000: DCMTK (which already parsed the file) hands out the frame's fragments, OpenJPEG
  // decodes them from memory (see Jpeg2000Decoder.h for why not GDCM).
  bool openJpeg2000(std::string* why) {
    DcmPixelData* px = dynamic_cast<DcmPixelData*>(pixels_);
    DcmPixelSequence* seq = nullptr;
    if (!px || px->getEncapsulatedRepresentation(static_cast<E_TransferSyntax>(file_.transferSyntax), nullptr, seq).bad() ||
        !seq || seq->card() < 2) {
      *why = "its JPEG 2000 pixel data has no fragments";
      return false;
    }
    // Item 0 is the offset table. A frame starts at a fragment that starts a codestream (SOC
    // marker FF4F) or a JP2 file (box 0000000C 6A502020), unless there is one fragment per frame.
    const unsigned long n = seq->card();
    const bool onePerFrame = n - 1 == static_cast<unsigned long>(file_.numberOfFrames);
    for (unsigned long i = 1; i < n; ++i) {
      DcmPixelItem* item = nullptr;
      Uint8* bytes = nullptr;
      if (seq->getItem(item, i).bad() || !item || item->getUint8Array(bytes).bad()) {
        *why = "fragment " + std::to_string(i) + " of its JPEG 2000 data cannot be read";
        return false;
      }
      const Uint32 len = item->getLength();
      const bool starts = len >= 4 && ((bytes[0] == 0xFF && bytes[1] == 0x4F) ||
                                       (bytes[0] == 0 && bytes[1] == 0 && bytes[2] == 0 && bytes[3] == 0x0C));
      if (fragments_.empty() || onePerFrame || (file_.numberOfFrames > 1 && starts)) fragments_.emplace_back();
      fragments_.back().push_back({bytes, len});
    }
    if (fragments_.size() != static_cast<std::size_t>(file_.numberOfFrames)) {
      *why = "its JPEG 2000 data holds " + std::to_string(fragments_.size()) + " codestreams for " +
             std::to_string(file_.numberOfFrames) + " frames";
      return false;
    }
    jpeg2000_ = true;
    return true;
  }

  std::size_t readJpeg2000(int index, uint8_t* buf, std::string* why) {
    std::vector<uint8_t> stream;
    for (const auto& [bytes, len] : fragments_[static_cast<std::size_t>(index)])
      stream.insert(stream.end(), bytes, bytes + len);
    bool isSigned = false;
    if (!Jpeg2000Decoder::decode(stream.data(), stream.size(), file_.columns, file_.rows,
                                 file_.bitsAllocated, buf, &isSigned, why)) {
      *why += " (frame " + std::to_string(index + 1) + ")";
      return 0;
    }
    // OpenJPEG returns values, already sign-extended to the full word.
    layout_.bitsStored = layout_.bitsAllocated;
    layout_.highBit = layout_.bitsAllocated - 1;
    layout_.isSigned = isSigned;
    return frameBytes_;
  }

  const DicomFile& file_;
  std::shared_ptr<DcmFileFormat> ff_;
  DcmElement* pixels_ = nullptr;
  DcmFileCache cache_;
  Uint32 nextFragment_ = 0;
  int lastFrame_ = -2;
  std::vector<uint8_t> scratch_;
  bool jpeg2000_ = false;
  std::vector<std::vector<std::pair<const Uint8*, Uint32>>> fragments_;  // per frame
  SampleLayout layout_{file_.bitsAllocated, file_.bitsStored, file_.highBit,
                       file_.pixelRepresentation == 1, 1, 0};
  std::size_t frameBytes_ = file_.frameBytes();
};

struct TypeChoice {
  ScalarType type = ScalarType::Int16;
  // Integral rescale whose theoretical range exceeds int16 (CT stored as signed 16 bit): try
  // int16 and decode again as float32 only if a value really does not fit.
  bool optimistic = false;
  bool rescaled = false;
};

TypeChoice chooseType(const std::vector<const DicomFile*>& files,
                      const std::vector<const DicomFrame*>& frames) {
  TypeChoice t;
  bool integral = true;
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const DicomFrame& f = *frames[i];
    SampleLayout l{files[i]->bitsAllocated, files[i]->bitsStored, files[i]->highBit,
                   files[i]->pixelRepresentation == 1, f.rescaleSlope, f.rescaleIntercept};
    t.rescaled = t.rescaled || !l.identity();
    integral = integral && f.rescaleSlope == std::round(f.rescaleSlope) &&
               f.rescaleIntercept == std::round(f.rescaleIntercept);
    const double a = l.storedMin() * l.slope + l.intercept, b = l.storedMax() * l.slope + l.intercept;
    lo = std::min({lo, a, b});
    hi = std::max({hi, a, b});
  }
  const DicomFile& f = *files.front();
  const bool s = f.pixelRepresentation == 1;
  if (!t.rescaled) {
    t.type = f.bitsAllocated == 8    ? (s ? ScalarType::Int8 : ScalarType::UInt8)
             : f.bitsAllocated == 16 ? (s ? ScalarType::Int16 : ScalarType::UInt16)
                                     : (s ? ScalarType::Int32 : ScalarType::UInt32);
  } else if (integral && lo >= -32768 && hi <= 32767) {
    t.type = ScalarType::Int16;
  } else if (integral) {
    t.type = ScalarType::Int16;
    t.optimistic = true;
  } else {
    t.type = ScalarType::Float32;
  }
  return t;
}

// Decodes every planned frame into vol; false when nothing decoded or (stopOnClamp) when a
// value did not fit Out.
template <typename Out>
bool decodeAll(const std::vector<DicomFile>& files, const std::vector<FrameRef>& frames,
               const SlicePlan& plan, int threads, Volume* vol, std::vector<Warning>* warnings,
               bool stopOnClamp, bool* clampedOut) {
  const ImageGeometry& g = vol->geometry();
  const std::size_t sliceVoxels = static_cast<std::size_t>(g.dims[0]) * static_cast<std::size_t>(g.dims[1]);
  Out* out = vol->data<Out>();
  const std::size_t slices = plan.slots.size();
  std::vector<Status> status(slices, Status::Missing);
  std::vector<std::size_t> valid(slices, 0);  // samples decoded per slice
  std::vector<std::string> problem(slices);

  // One job per file, its frames in stream order (codecs like sequential access).
  std::map<int, std::vector<std::pair<int, int>>> byFile;
  for (std::size_t k = 0; k < slices; ++k) {
    const int idx = plan.slots[k];
    if (idx < 0) continue;
    const FrameRef& r = frames[static_cast<std::size_t>(idx)];
    byFile[r.file].push_back({r.frame, static_cast<int>(k)});
  }
  std::vector<std::pair<int, std::vector<std::pair<int, int>>>> jobs(byFile.begin(), byFile.end());
  for (auto& j : jobs) std::sort(j.second.begin(), j.second.end());
  std::vector<std::vector<uint8_t>> scratch(static_cast<std::size_t>(std::max(1, threads)));
  std::atomic<bool> clamped{false};

  parallelFor(jobs.size(), threads, [&](std::size_t ji, int worker) {
    const DicomFile& file = files[static_cast<std::size_t>(jobs[ji].first)];
    try {
      FrameSource src(file);
      std::string why;
      const bool opened = src.open(&why);
      for (const auto& [frameIndex, k] : jobs[ji].second) {
        const auto ks = static_cast<std::size_t>(k);
        if (stopOnClamp && clamped.load()) return;
        if (!opened) {
          status[ks] = Status::Failed;
          problem[ks] = baseName(file.path) + ": " + why;
          continue;
        }
        const DicomFrame& fr = file.frames[static_cast<std::size_t>(frameIndex)];
        SampleLayout l = src.layout();
        l.slope = fr.rescaleSlope;
        l.intercept = fr.rescaleIntercept;
        Out* dst = out + ks * sliceVoxels;
        const std::size_t need = src.frameBytes();
        const bool direct = !file.encapsulated && l.plain() && l.identity() &&
                            sizeof(Out) * 8 == static_cast<std::size_t>(l.bitsAllocated) &&
                            std::is_integral_v<Out> && std::is_signed_v<Out> == l.isSigned &&
                            need == sliceVoxels * sizeof(Out);
        uint8_t* buf = reinterpret_cast<uint8_t*>(dst);
        if (!direct) {
          auto& s = scratch[static_cast<std::size_t>(worker)];
          if (s.size() < need) s.resize(need);
          buf = s.data();
        }
        const std::size_t got = src.read(frameIndex, buf, &why);
        const std::size_t bytesPerSample = static_cast<std::size_t>(l.bitsAllocated / 8);
        const std::size_t samples = std::min(sliceVoxels, got / bytesPerSample);
        if (!direct && samples > 0 && convertFrame(buf, samples, l, dst) > 0) clamped = true;
        valid[ks] = samples;
        if (got == 0 && !why.empty()) {
          status[ks] = Status::Failed;
          problem[ks] = baseName(file.path) + ": " + why;
        } else if (samples < sliceVoxels) {
          status[ks] = Status::Truncated;
          problem[ks] = baseName(file.path) + (file.numberOfFrames > 1 ? " frame " + std::to_string(frameIndex + 1) : "") +
                        " (" + std::to_string(samples) + " of " + std::to_string(sliceVoxels) + " pixels)";
        } else {
          status[ks] = Status::Ok;
        }
      }
    } catch (const std::exception& e) {
      for (const auto& [frameIndex, k] : jobs[ji].second) {
        status[static_cast<std::size_t>(k)] = Status::Failed;
        problem[static_cast<std::size_t>(k)] = baseName(file.path) + ": " + e.what();
      }
    }
  });

  *clampedOut = clamped.load();
  if (stopOnClamp && *clampedOut) return false;
  // The fill value for gaps: the darkest decoded voxel (air in CT, background in MR). Only
  // computed when something needs filling.
  if (std::all_of(valid.begin(), valid.end(), [](std::size_t n) { return n == 0; })) return false;
  const bool needsFill = !plan.shifts.empty() ||
                         std::any_of(valid.begin(), valid.end(), [&](std::size_t n) { return n < sliceVoxels; });
  Out fill = 0;
  if (needsFill) {
    bool any = false;
    for (std::size_t k = 0; k < slices; ++k) {
      if (valid[k] == 0) continue;
      const Out* s = out + k * sliceVoxels;
      const Out m = *std::min_element(s, s + valid[k]);
      fill = any ? std::min(fill, m) : m;
      any = true;
    }
  }
  std::vector<std::string> truncated, failed;
  for (std::size_t k = 0; k < slices; ++k) {
    if (status[k] == Status::Truncated) truncated.push_back(problem[k]);
    if (status[k] == Status::Failed) failed.push_back(problem[k]);
    std::fill(out + k * sliceVoxels + valid[k], out + (k + 1) * sliceVoxels, fill);
  }
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size() && i < 3; ++i) s += (i ? "; " : "") + v[i];
    return v.size() > 3 ? s + "; ..." : s;
  };
  if (!truncated.empty())
    warnings->push_back({"truncated", std::to_string(truncated.size()) +
                                          " slice(s) have less pixel data than Rows x Columns x "
                                          "BitsAllocated; the missing pixels are filled with the "
                                          "minimum value: " + list(truncated)});
  if (!failed.empty())
    warnings->push_back({"decode-failed", std::to_string(failed.size()) +
                                              " slice(s) could not be decoded and are filled with "
                                              "the minimum value: " + list(failed)});
  if (!plan.shifts.empty()) {
    std::vector<std::vector<double>> tmp(static_cast<std::size_t>(std::max(1, threads)));
    parallelFor(slices, threads, [&](std::size_t k, int worker) {
      const auto& s = plan.shifts[k];
      if (s[0] != 0 || s[1] != 0)
        shiftSlice(out + k * sliceVoxels, g.dims[0], g.dims[1], s[0], s[1], static_cast<double>(fill),
                   &tmp[static_cast<std::size_t>(worker)]);
    });
  }
  return true;
}

}  // namespace

std::shared_ptr<Volume> PixelDecoder::decode(const std::vector<DicomFile>& files,
                                             const std::vector<FrameRef>& frames,
                                             const SlicePlan& plan, int threads,
                                             std::vector<Warning>* warnings, std::string* error) {
  initDicomLibraries();
  std::vector<const DicomFile*> usedFiles;
  std::vector<const DicomFrame*> usedFrames;
  for (int idx : plan.slots) {
    if (idx < 0) continue;
    const FrameRef& r = frames[static_cast<std::size_t>(idx)];
    usedFiles.push_back(&files[static_cast<std::size_t>(r.file)]);
    usedFrames.push_back(&usedFiles.back()->frames[static_cast<std::size_t>(r.frame)]);
  }
  const std::string where = usedFiles.empty() ? std::string("the series")
                                              : "the series of '" + usedFiles.front()->path + "'";
  if (usedFiles.empty()) {
    *error = "no frames to decode in " + where;
    return nullptr;
  }
  const TypeChoice t = chooseType(usedFiles, usedFrames);
  std::shared_ptr<Volume> vol;
  bool ok = false;
  for (ScalarType type : {t.type, ScalarType::Float32}) {
    vol.reset();
    // The workstation's one memory guard (io/common/MemoryGuard.h): MemAvailable before allocating.
    const auto& d = plan.geometry.dims;
    const auto bytes = checkedVolumeBytes(static_cast<std::uint64_t>(d[0]), static_cast<std::uint64_t>(d[1]),
                                          static_cast<std::uint64_t>(d[2]), scalarSize(type));
    if (!bytes) {
      *error = "cannot load " + where + ": its size " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
               std::to_string(d[2]) + " overflows; check the files' Rows/Columns";
      return nullptr;
    }
    if (!checkAllocation(*bytes, "cannot load " + where, error)) return nullptr;
    try {
      vol = std::make_shared<Volume>(plan.geometry, type);
    } catch (const std::bad_alloc&) {
      *error = "cannot load " + where + ": out of memory for " + formatByteCount(*bytes) +
               "; close other programs or load a smaller series";
      return nullptr;
    }
    std::vector<Warning> w;
    bool clamped = false;
    const bool stop = t.optimistic && type == ScalarType::Int16;
    switch (type) {
      case ScalarType::UInt8: ok = decodeAll<uint8_t>(files, frames, plan, threads, vol.get(), &w, false, &clamped); break;
      case ScalarType::Int8: ok = decodeAll<int8_t>(files, frames, plan, threads, vol.get(), &w, false, &clamped); break;
      case ScalarType::UInt16: ok = decodeAll<uint16_t>(files, frames, plan, threads, vol.get(), &w, false, &clamped); break;
      case ScalarType::Int16: ok = decodeAll<int16_t>(files, frames, plan, threads, vol.get(), &w, stop, &clamped); break;
      case ScalarType::UInt32: ok = decodeAll<uint32_t>(files, frames, plan, threads, vol.get(), &w, false, &clamped); break;
      case ScalarType::Int32: ok = decodeAll<int32_t>(files, frames, plan, threads, vol.get(), &w, false, &clamped); break;
      default: ok = decodeAll<float>(files, frames, plan, threads, vol.get(), &w, false, &clamped); break;
    }
    if (stop && clamped) continue;  // a rescaled value outside int16: decode again as float32
    warnings->insert(warnings->end(), w.begin(), w.end());
    break;
  }
  if (!ok) {
    *error = "no pixel data could be decoded in " + where;
    for (const Warning& x : *warnings)
      if (x.code == "decode-failed" || x.code == "truncated") *error += " (" + x.message + ")";
    *error += "; check that the files are complete";
    return nullptr;
  }
  if (t.rescaled) {
    std::set<std::pair<double, double>> pairs;
    for (const DicomFrame* f : usedFrames) pairs.insert({f->rescaleSlope, f->rescaleIntercept});
    const DicomFile& f0 = *usedFiles.front();
    // RescaleType "US" means unspecified; CT without a RescaleType is in HU (PS3.3 C.8.2.1).
    std::string units = f0.rescaleType == "US" ? "" : !f0.rescaleType.empty() ? f0.rescaleType
                        : f0.modality == "CT" ? "HU" : "";
    std::string msg = pairs.size() == 1 ? "RescaleSlope " + number(pairs.begin()->first) +
                                              " and RescaleIntercept " + number(pairs.begin()->second)
                                        : std::to_string(pairs.size()) + " different RescaleSlope/Intercept pairs (per slice)";
    msg += " applied; values are " + (units.empty() ? std::string("rescaled") : units) + ", stored as " +
           scalarTypeName(vol->scalarType());
    warnings->push_back({"rescaled", msg});
  }
  if (std::any_of(usedFiles.begin(), usedFiles.end(), [](const DicomFile* f) { return f->photometric == "MONOCHROME1"; }))
    warnings->push_back({"monochrome1", "PhotometricInterpretation is MONOCHROME1 (low values display "
                                        "bright); values are kept as stored, invert the window to "
                                        "view them as the modality shows them"});
  return vol;
}

}  // namespace fivrs::dicom
