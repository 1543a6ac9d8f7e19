#include "DicomReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

#include "DicomScanner.h"
#include "Parallel.h"
#include "PixelDecoder.h"
#include "SeriesGrouper.h"
#include "SliceGeometry.h"

namespace fivrs {

using namespace dicom;
namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string baseName(const std::string& p) { return fs::path(p).filename().string(); }

// Descriptions go into JSON and file headers: make them valid UTF-8. Latin-1 (ISO_IR 100, the
// most common non-ASCII set in DICOM) is converted; any other invalid byte becomes '?'.
std::string toUtf8(const std::string& s, const std::string& charset) {
  std::string out;
  const bool latin1 = charset.find("ISO_IR 100") != std::string::npos ||
                      charset.find("ISO 2022 IR 100") != std::string::npos;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out += (c < 0x20 && c != '\t') ? ' ' : static_cast<char>(c);
    } else if (latin1) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      const int len = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 0;
      bool valid = len > 0 && i + static_cast<std::size_t>(len) <= s.size();
      for (int k = 1; valid && k < len; ++k)
        valid = (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0xC0) == 0x80;
      if (!valid) {
        out += '?';
        continue;
      }
      out.append(s, i, static_cast<std::size_t>(len));
      i += static_cast<std::size_t>(len - 1);
    }
  }
  return out;
}

struct Planned {
  const FrameGroup* group = nullptr;
  SlicePlan plan;
  std::string id;
};

struct Analysis {
  std::vector<DicomFile> files;
  Grouping grouping;
  std::vector<Planned> volumes;
  std::vector<RejectedInput> rejected;
  int notDicom = 0;
  std::string error;
};

Analysis analyse(const std::string& path, const std::atomic<bool>* cancel,
                 const std::function<void(int, int)>& progress, bool forDecoding) {
  Analysis a;
  std::vector<std::string> paths;
  if (!DicomScanner::collectFiles(path, &paths, &a.error)) return a;
  std::error_code ec;
  const bool singleFile = !fs::is_directory(path, ec) && paths.size() == 1 && paths.front() == path;
  if (paths.empty()) {
    a.error = "no files in '" + path + "'; pick a folder that holds DICOM images";
    return a;
  }
  a.files = DicomScanner::readHeaders(paths, defaultThreadCount(), cancel, progress, forDecoding);
  if (cancel && cancel->load()) {
    a.error = "scanning '" + path + "' was cancelled";
    return a;
  }
  for (const DicomFile& f : a.files) {
    if (f.ok()) continue;
    if (singleFile) {
      a.error = "cannot read '" + path + "' as DICOM: " + f.error +
                "; check that it is a complete DICOM image file";
      return a;
    }
    // Stray non-DICOM files in a folder (notes, thumbnails) are skipped quietly; anything that
    // claims to be DICOM but cannot be read is reported.
    const bool claimsDicom = !f.notDicom || lower(fs::path(f.path).extension().string()) == ".dcm";
    if (claimsDicom)
      a.rejected.push_back({baseName(f.path), 1, "cannot read '" + f.path + "': " + f.error});
    else
      ++a.notDicom;
  }
  a.grouping = SeriesGrouper::group(a.files);
  a.rejected.insert(a.rejected.end(), a.grouping.rejected.begin(), a.grouping.rejected.end());
  for (const FrameGroup& g : a.grouping.groups) {
    std::vector<const DicomFrame*> frames;
    std::vector<const DicomFile*> files;
    for (const FrameRef& r : g.frames) {
      files.push_back(&a.files[static_cast<std::size_t>(r.file)]);
      frames.push_back(&files.back()->frames[static_cast<std::size_t>(r.frame)]);
    }
    SliceLayout layout = SliceGeometry::plan(frames, files, g.positioned);
    if (!layout.leftAlone.empty())
      a.rejected.push_back({g.id, layout.leftAloneFrames, layout.leftAlone.front() +
                                                              (layout.leftAlone.size() > 1 ? " (and others)" : "") +
                                                              "; a single slice is not loaded as a volume"});
    for (std::size_t k = 0; k < layout.plans.size(); ++k) {
      Planned p;
      p.group = &g;
      p.plan = std::move(layout.plans[k]);
      p.id = layout.plans.size() == 1 ? g.id
             : g.id + (g.id.find('#') == std::string::npos ? "#" : ".") + std::to_string(k + 1);
      a.volumes.push_back(std::move(p));
    }
  }
  return a;
}

const DicomFile& firstFile(const Analysis& a, const Planned& p) {
  return a.files[static_cast<std::size_t>(p.group->frames.front().file)];
}

std::string dimsText(const ImageGeometry& g) {
  return std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) + "x" + std::to_string(g.dims[2]);
}

}  // namespace

bool looksLikeDicom(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    int checked = 0;
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec), end;
    for (; !ec && it != end && checked < 64; it.increment(ec)) {
      std::error_code fec;
      if (!it->is_regular_file(fec)) continue;
      ++checked;
      if (lower(it->path().filename().string()) == "dicomdir" || DicomScanner::sniff(it->path().string()))
        return true;
    }
    return false;
  }
  const std::string name = lower(fs::path(path).filename().string());
  if (name == "dicomdir") return true;
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".dcm" || ext == ".dicom") return true;
  return fs::is_regular_file(path, ec) && DicomScanner::sniff(path);
}

LoadResult readDicom(const std::string& path, const LoadOptions& options) {
  LoadResult r;
  r.path = path;
  r.format = "dicom";
  // The caller's progress callback gets the header pass as the first half and the pixel
  // decoding, volume by volume, as the second; returning false from it cancels.
  std::atomic<bool> cancelled{false};
  auto report = [&](double fraction, const std::string& stage) {
    if (options.progress && !options.progress(fraction, stage)) cancelled = true;
    return !cancelled;
  };
  Analysis a = analyse(path, &cancelled, [&](int done, int total) {
    report(total > 0 ? 0.5 * done / total : 0.0, "Reading DICOM headers (" + std::to_string(done) + "/" + std::to_string(total) + ")");
  }, true);
  if (cancelled) {
    r.error = "cancelled";
    return r;
  }
  r.rejected = a.rejected;
  if (!a.error.empty()) {
    r.error = a.error;
    return r;
  }
  std::vector<const Planned*> chosen;
  for (const Planned& p : a.volumes)
    if (options.seriesUid.empty() || p.group->seriesUid == options.seriesUid || p.id == options.seriesUid)
      chosen.push_back(&p);
  if (!options.seriesUid.empty() && chosen.empty()) {
    std::string list;
    for (const Planned& p : a.volumes) {
      const DicomFile& f = firstFile(a, p);
      list += (list.empty() ? "" : ", ") + p.id + " (" + f.modality + " " + toUtf8(f.seriesDescription, f.characterSet) + ")";
    }
    r.error = "series '" + options.seriesUid + "' is not in '" + path + "'; " +
              (list.empty() ? std::string("it holds no loadable series") : "it holds: " + list +
               "; pass one of these UIDs to --series");
    return r;
  }
  for (std::size_t n = 0; n < chosen.size(); ++n) {
    const Planned* p = chosen[n];
    if (!report(0.5 + 0.5 * double(n) / double(chosen.size()), "Decoding " + p->id)) {
      r.datasets.clear();
      r.error = "cancelled";
      return r;
    }
    const DicomFile& f = firstFile(a, *p);
    std::vector<Warning> warnings = p->group->warnings;
    warnings.insert(warnings.end(), p->plan.warnings.begin(), p->plan.warnings.end());
    std::vector<FrameRef> refs = p->group->frames;
    std::string why;
    std::shared_ptr<Volume> vol = PixelDecoder::decode(a.files, refs, p->plan, defaultThreadCount(), &warnings, &why);
    // The parsed headers of these files are no longer needed (another part of the same file
    // would parse it again).
    for (const FrameRef& ref : refs) a.files[static_cast<std::size_t>(ref.file)].dataset.reset();
    if (!vol) {
      r.rejected.push_back({p->id, static_cast<int>(refs.size()), why});
      continue;
    }
    auto d = std::make_shared<Dataset>();
    d->id = p->id;
    d->modality = f.modality;
    const std::string desc = toUtf8(f.seriesDescription, f.characterSet);
    const std::string study = toUtf8(f.studyDescription, f.characterSet);
    const std::string series = f.seriesNumber.empty() ? std::string() : " series " + f.seriesNumber;
    d->name = !desc.empty() ? desc : (f.modality.empty() ? std::string("DICOM") : f.modality) + series;
    const std::size_t hash = p->id.find('#');
    if (hash != std::string::npos) d->name += " (" + p->id.substr(hash) + ")";
    d->description = (f.modality.empty() ? std::string("DICOM") : f.modality) + series +
                     (desc.empty() ? std::string() : ": " + desc) +
                     (study.empty() ? std::string() : "; study: " + study) + "; " + dimsText(vol->geometry());
    d->sourcePath = path;
    d->format = "dicom";
    d->image = std::move(vol);
    d->warnings = std::move(warnings);
    r.datasets.push_back(std::move(d));
  }
  if (r.datasets.empty()) {
    std::string why;
    for (std::size_t i = 0; i < r.rejected.size() && i < 2; ++i)
      why += (i ? "; " : "") + r.rejected[i].reason;
    if (why.empty())
      why = std::to_string(a.files.size()) + " file(s) read, " +
            (a.notDicom ? std::to_string(a.notDicom) + " of them not DICOM" : std::string("none with images"));
    r.error = "no loadable image volume in '" + path + "': " + why +
              "; open a CT or MR series (a folder of slices, a multi-frame file or a DICOMDIR)";
  }
  return r;
}

std::vector<DicomSeriesInfo> scanDicomSeries(const std::string& path, const std::atomic<bool>* cancel,
                                             const std::function<void(int, int)>& progress,
                                             std::string* error) {
  std::vector<DicomSeriesInfo> out;
  Analysis a = analyse(path, cancel, progress, false);
  if (!a.error.empty()) {
    if (error) *error = a.error;
    return out;
  }
  std::map<std::string, std::size_t> bySeries;
  auto infoFor = [&](const std::string& uid, const DicomFile* f) -> DicomSeriesInfo& {
    auto it = bySeries.find(uid);
    if (it != bySeries.end()) return out[it->second];
    DicomSeriesInfo s;
    s.seriesUid = uid;
    if (f) {
      s.patientName = toUtf8(f->patientName, f->characterSet);
      s.patientId = toUtf8(f->patientId, f->characterSet);
      s.studyUid = f->studyUid;
      s.studyDate = f->studyDate;
      s.studyDescription = toUtf8(f->studyDescription, f->characterSet);
      s.modality = f->modality;
      s.description = toUtf8(f->seriesDescription, f->characterSet);
      s.seriesNumber = f->seriesNumber;
    }
    bySeries[uid] = out.size();
    out.push_back(s);
    return out.back();
  };
  for (const Planned& p : a.volumes) {
    DicomSeriesInfo& s = infoFor(p.group->seriesUid, &firstFile(a, p));
    s.images += static_cast<int>(std::count_if(p.plan.slots.begin(), p.plan.slots.end(), [](int i) { return i >= 0; }));
    s.dims.push_back(dimsText(p.plan.geometry));
    s.warnings.insert(s.warnings.end(), p.group->warnings.begin(), p.group->warnings.end());
    s.warnings.insert(s.warnings.end(), p.plan.warnings.begin(), p.plan.warnings.end());
  }
  for (const RejectedInput& r : a.rejected) {
    if (bySeries.count(r.id)) continue;
    DicomSeriesInfo& s = infoFor(r.id, nullptr);
    s.loadable = false;
    s.images = r.files;
    s.warnings.push_back({"rejected", r.reason});
  }
  return out;
}

}  // namespace fivrs
