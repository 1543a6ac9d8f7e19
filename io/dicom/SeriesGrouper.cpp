#include "SeriesGrouper.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace fivrs::dicom {

namespace {

const DicomFrame& frameOf(const std::vector<DicomFile>& files, const FrameRef& r) {
  return files[static_cast<std::size_t>(r.file)].frames[static_cast<std::size_t>(r.frame)];
}

bool isPositioned(const DicomFrame& f) { return f.hasPosition && f.hasOrientation; }

Vec3 normalOf(const std::array<double, 6>& o) {
  Vec3 n{o[1] * o[5] - o[2] * o[4], o[2] * o[3] - o[0] * o[5], o[0] * o[4] - o[1] * o[3]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0)
    for (double& c : n) c /= len;
  return n;
}

// A bucket of frames that can share one voxel grid.
struct Bucket {
  const DicomFile* file = nullptr;   // representative (sizes, bits)
  const DicomFrame* frame = nullptr; // representative (orientation, spacing)
  bool positioned = false;
  int ownFile = -1;  // unpositioned multi-frame files stay on their own
  std::vector<FrameRef> frames;
};

bool sameGridKind(const Bucket& b, const DicomFile& f, const DicomFrame& fr, bool positioned,
                  int ownFile) {
  if (b.positioned != positioned || b.ownFile != ownFile) return false;
  if (b.file->rows != f.rows || b.file->columns != f.columns ||
      b.file->bitsAllocated != f.bitsAllocated ||
      b.file->pixelRepresentation != f.pixelRepresentation)
    return false;
  for (int i = 0; i < 2; ++i) {
    const double a = b.frame->pixelSpacing[static_cast<std::size_t>(i)];
    const double c = fr.pixelSpacing[static_cast<std::size_t>(i)];
    if (std::abs(a - c) > 1e-3 * std::max(a, c)) return false;
  }
  if (positioned)
    for (std::size_t i = 0; i < 6; ++i)
      if (std::abs(b.frame->orientation[i] - fr.orientation[i]) > 1e-3) return false;
  return true;
}

bool hasRepeatedPositions(const std::vector<DicomFile>& files, const std::vector<FrameRef>& refs) {
  if (refs.size() < 2) return false;
  const Vec3 n = normalOf(frameOf(files, refs.front()).orientation);
  std::vector<double> d;
  d.reserve(refs.size());
  for (const FrameRef& r : refs) {
    const Vec3& p = frameOf(files, r).position;
    d.push_back(p[0] * n[0] + p[1] * n[1] + p[2] * n[2]);
  }
  std::sort(d.begin(), d.end());
  for (std::size_t i = 1; i < d.size(); ++i)
    if (d[i] - d[i - 1] < SeriesGrouper::kSamePositionMm) return true;
  return false;
}

// Splits frames that repeat positions by the first soft key that separates them cleanly.
std::vector<std::pair<std::string, std::vector<FrameRef>>> splitRepeats(
    const std::vector<DicomFile>& files, const std::vector<FrameRef>& refs) {
  using Key = std::function<const std::string&(const DicomFrame&)>;
  const std::pair<const char*, Key> keys[] = {
      {"echo", [](const DicomFrame& f) -> const std::string& { return f.echoKey; }},
      {"temporal position", [](const DicomFrame& f) -> const std::string& { return f.temporalKey; }},
      {"acquisition", [](const DicomFrame& f) -> const std::string& { return f.acquisitionKey; }}};
  if (hasRepeatedPositions(files, refs)) {
    for (const auto& [name, key] : keys) {
      std::map<std::string, std::vector<FrameRef>> parts;
      for (const FrameRef& r : refs) parts[key(frameOf(files, r))].push_back(r);
      if (parts.size() < 2) continue;
      bool clean = true;
      for (const auto& [value, part] : parts) clean = clean && !hasRepeatedPositions(files, part);
      if (!clean) continue;
      std::vector<std::pair<std::string, std::vector<FrameRef>>> out;
      for (auto& [value, part] : parts)
        out.emplace_back(std::string(name) + " " + (value.empty() ? "(none)" : value),
                         std::move(part));
      return out;
    }
  }
  return {{std::string(), refs}};
}

std::string describeGrid(const DicomFile& f, const DicomFrame& fr, bool positioned) {
  std::ostringstream s;
  s << f.columns << "x" << f.rows;
  if (positioned) {
    s << ", orientation [";
    for (std::size_t i = 0; i < 6; ++i) s << (i ? "," : "") << std::round(fr.orientation[i] * 1e4) / 1e4;
    s << "]";
  } else {
    s << ", without positions";
  }
  return s.str();
}

double seriesNumberOf(const DicomFile& f) {
  char* end = nullptr;
  const double v = std::strtod(f.seriesNumber.c_str(), &end);
  return end && end != f.seriesNumber.c_str() ? v : 1e18;
}

struct SeriesIssues {
  int colour = 0, unsupported = 0, files = 0;
  std::string unsupportedWhy, colourWhy;
};

// Files whose NumberOfFrames claimed more frames than their pixel data holds (DicomScanner
// loaded only those): one `truncated` warning naming them.
void addFramesProblems(const std::vector<DicomFile>& files, FrameGroup* g) {
  std::set<int> seen;
  std::string list;
  int n = 0;
  for (const FrameRef& r : g->frames) {
    const DicomFile& f = files[static_cast<std::size_t>(r.file)];
    if (f.framesProblem.empty() || !seen.insert(r.file).second) continue;
    if (++n <= 3) list += (n > 1 ? "; " : "") + f.framesProblem;
  }
  if (n == 0) return;
  g->warnings.push_back({"truncated", std::to_string(n) + " file(s) claim more frames than their pixel data "
                                                          "holds: " + list + (n > 3 ? "; ..." : "")});
}

}  // namespace

Grouping SeriesGrouper::group(const std::vector<DicomFile>& files) {
  Grouping out;
  // Series in first-seen order, with their frames.
  std::vector<std::string> order;
  std::map<std::string, std::vector<int>> seriesFiles;
  std::map<std::string, std::vector<int>> nonImages;
  std::map<std::string, SeriesIssues> issues;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const DicomFile& f = files[i];
    if (!f.ok() || f.isDicomDir) continue;
    const std::string uid = !f.seriesUid.empty()
                                ? f.seriesUid
                                : "(no SeriesInstanceUID) " +
                                      std::filesystem::path(f.path).parent_path().string();
    if (!f.notAnImage.empty()) {
      nonImages[uid].push_back(static_cast<int>(i));
      continue;
    }
    SeriesIssues& is = issues[uid];
    ++is.files;
    if (seriesFiles.find(uid) == seriesFiles.end()) {
      order.push_back(uid);
      seriesFiles[uid];
    }
    if (f.samplesPerPixel != 1 || (f.photometric != "MONOCHROME1" && f.photometric != "MONOCHROME2")) {
      ++is.colour;
      is.colourWhy = f.photometric.empty() ? "no PhotometricInterpretation" : f.photometric;
      continue;
    }
    if (!f.transferSyntaxProblem.empty()) {
      ++is.unsupported;
      is.unsupportedWhy = f.transferSyntaxProblem;
      continue;
    }
    seriesFiles[uid].push_back(static_cast<int>(i));
  }

  for (const auto& [uid, list] : nonImages) {
    const DicomFile& f = files[static_cast<std::size_t>(list.front())];
    out.rejected.push_back({uid, static_cast<int>(list.size()),
                            (f.modality.empty() ? std::string() : f.modality + " object with ") +
                                f.notAnImage + "; it is not an image volume"});
  }

  std::vector<std::pair<double, FrameGroup>> sorted;
  for (const std::string& uid : order) {
    const SeriesIssues& is = issues[uid];
    std::vector<Bucket> buckets;
    for (int fi : seriesFiles[uid]) {
      const DicomFile& f = files[static_cast<std::size_t>(fi)];
      for (const DicomFrame& fr : f.frames) {
        const bool positioned = isPositioned(fr);
        const int ownFile = !positioned && f.numberOfFrames > 1 ? fi : -1;
        auto it = std::find_if(buckets.begin(), buckets.end(), [&](const Bucket& b) {
          return sameGridKind(b, f, fr, positioned, ownFile);
        });
        if (it == buckets.end()) {
          buckets.push_back({&f, &fr, positioned, ownFile, {}});
          it = buckets.end() - 1;
        }
        it->frames.push_back({fi, fr.frameIndex});
      }
    }

    // Unpositioned single-frame images can only be stacked in InstanceNumber order.
    for (Bucket& b : buckets)
      if (!b.positioned && b.ownFile < 0)
        std::stable_sort(b.frames.begin(), b.frames.end(), [&](const FrameRef& a, const FrameRef& c) {
          return frameOf(files, a).instanceNumber < frameOf(files, c).instanceNumber;
        });

    // Single slices beside other kinds of images are localizers or radial sets.
    int multi = 0, singles = 0;
    for (const Bucket& b : buckets) (b.frames.size() > 1 ? multi : singles)++;
    std::vector<const Bucket*> kept;
    if (buckets.size() > 1 && singles > 0) {
      if (multi == 0)
        out.rejected.push_back({uid, singles,
                                std::to_string(singles) + " single images in " +
                                    std::to_string(buckets.size()) +
                                    " different orientations or sizes (a localizer or radial "
                                    "set) form no volume"});
      else
        out.rejected.push_back({uid, singles,
                                std::to_string(singles) +
                                    " single image(s) with an orientation or size of their own "
                                    "(localizer) left out of the series' volumes"});
      for (const Bucket& b : buckets)
        if (b.frames.size() > 1) kept.push_back(&b);
    } else {
      for (const Bucket& b : buckets) kept.push_back(&b);
    }

    std::vector<FrameGroup> groups;
    for (const Bucket* b : kept) {
      const auto parts = b->positioned ? splitRepeats(files, b->frames)
                                       : std::vector<std::pair<std::string, std::vector<FrameRef>>>{
                                             {std::string(), b->frames}};
      for (const auto& [label, refs] : parts) {
        FrameGroup g;
        g.seriesUid = uid;
        g.frames = refs;
        g.positioned = b->positioned;
        if (kept.size() > 1)
          g.warnings.push_back({"mixed-series",
                                "series " + uid + " holds " + std::to_string(kept.size()) +
                                    " kinds of images (different orientation, size or spacing); "
                                    "loaded as separate volumes, this one " +
                                    describeGrid(*b->file, *b->frame, b->positioned)});
        if (parts.size() > 1)
          g.warnings.push_back({"mixed-series",
                                "series " + uid + " repeats its slice positions for " +
                                    std::to_string(parts.size()) +
                                    " values of one attribute; loaded as separate volumes, this "
                                    "one is " + label});
        groups.push_back(std::move(g));
      }
    }
    if (groups.empty()) {
      if (is.unsupported > 0)
        out.rejected.push_back({uid, is.unsupported,
                                "unsupported-transfer-syntax: " + is.unsupportedWhy +
                                    "; convert the files to an uncompressed transfer syntax "
                                    "(e.g. with dcmdjpeg, dcmdrle or dcmdjpls from DCMTK) and load them again"});
      if (is.colour > 0)
        out.rejected.push_back({uid, is.colour,
                                "colour images (" + is.colourWhy +
                                    ") are not loaded as volumes; the workstation reads "
                                    "greyscale CT/MR"});
      continue;
    }
    for (std::size_t k = 0; k < groups.size(); ++k) {
      FrameGroup& g = groups[k];
      g.id = groups.size() > 1 ? uid + "#" + std::to_string(k + 1) : uid;
      if (is.unsupported > 0)
        g.warnings.push_back({"unsupported-transfer-syntax",
                              std::to_string(is.unsupported) + " file(s) of this series were left "
                              "out: " + is.unsupportedWhy});
      if (is.colour > 0)
        g.warnings.push_back({"mixed-series", std::to_string(is.colour) +
                                                  " colour image(s) of this series were left out"});
      addFramesProblems(files, &g);
      const DicomFile& first = files[static_cast<std::size_t>(g.frames.front().file)];
      sorted.emplace_back(seriesNumberOf(first), std::move(g));
    }
  }
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [n, g] : sorted) out.groups.push_back(std::move(g));
  return out;
}

}  // namespace fivrs::dicom
